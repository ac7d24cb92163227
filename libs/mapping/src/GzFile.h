// Internal: write a serialised MRPT object as a gzip file (atomically), with
// zlib's run-length strategy at level 1. Grid maps and the scene's textures
// are long runs of equal bytes: RLE is ~25 % faster than the default strategy
// that CFileGZOutputStream uses, and smaller on them (carmen/aces scene
// 1.21 -> 1.16 MB, grid map 396 -> 350 kB). Readers see an ordinary gzip
// stream (CFileGZInputStream, COpenGLScene::loadFromFile, zcat).
#pragma once

#include <mrpt/io/CMemoryStream.h>
#include <mrpt/serialization/CArchive.h>
#include <mrpt/serialization/CSerializable.h>

#include <string>

namespace slamnav::mapping::detail {

/// Writes `bytes` gzip-compressed to `path` (temporary file + rename); throws
/// common::Error naming the file when it cannot.
void writeGzFile(const std::string& path, const void* bytes, std::size_t size);

/// `object` serialised as MRPT's archives do (`archive << object`), then gzipped.
template <class T>
void writeSerializedGz(const std::string& path, const T& object) {
  mrpt::io::CMemoryStream buffer;
  mrpt::serialization::archiveFrom(buffer) << object;
  writeGzFile(path, buffer.getRawBufferData(), std::size_t(buffer.getTotalBytesCount()));
}

}  // namespace slamnav::mapping::detail
