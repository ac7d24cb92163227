// Text files, plain or gzip (detected from the content, not the name): whole
// file into a string, or line by line with the position for progress.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

namespace slamnav::io {

/// Whole file, decompressed when gzip; throws InputError naming `path` when
/// missing, unreadable or corrupt.
std::string readTextFile(const std::string& path);

/// True when the file starts with the gzip magic bytes.
bool isGzipFile(const std::string& path);

class LineReader {
 public:
  /// Throws InputError naming `path` when it cannot be opened.
  explicit LineReader(const std::string& path);
  ~LineReader();

  /// The next line without its '\n' (and '\r'), or nullptr at end of file.
  /// Throws InputError when the compressed data is corrupt.
  const std::string* next();
  /// 1-based number of the line last returned.
  std::size_t lineNumber() const { return line_number_; }
  /// False when the last line returned ended without a newline (cut file).
  bool lastLineTerminated() const { return terminated_; }
  /// Fraction of the (compressed) file consumed.
  double fractionRead() const;
  const std::string& path() const { return path_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string path_;
  std::string line_;
  std::size_t line_number_ = 0;
  bool terminated_ = true;
};

}  // namespace slamnav::io
