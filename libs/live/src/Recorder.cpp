#include "slamnav/live/Recorder.h"

#include <fcntl.h>
#include <mrpt/io/CMemoryStream.h>
#include <mrpt/obs/CObservation.h>
#include <mrpt/serialization/CArchive.h>
#include <unistd.h>
#include <zlib.h>

#include <cerrno>
#include <cstring>
#include <vector>

#include "slamnav/common/Error.h"

namespace slamnav::live {

struct Recorder::Impl {
  int fd = -1;
  bool gz = false;
  z_stream z{};
  std::vector<unsigned char> out;

  void writeAll(const std::string& path, const unsigned char* p, std::size_t n) {
    while (n > 0) {
      const ssize_t w = ::write(fd, p, n);
      if (w < 0 && errno == EINTR) continue;
      if (w < 0) throw common::Error(path + ": cannot write recording: " + std::strerror(errno));
      p += w;
      n -= static_cast<std::size_t>(w);
    }
  }

  /// Deflate `n` bytes (flush mode per record) and write what came out.
  void deflateWrite(const std::string& path, const unsigned char* p, std::size_t n, int flush) {
    z.next_in = const_cast<unsigned char*>(p);
    z.avail_in = static_cast<uInt>(n);
    do {
      out.resize(64 * 1024);
      z.next_out = out.data();
      z.avail_out = static_cast<uInt>(out.size());
      ::deflate(&z, flush);
      writeAll(path, out.data(), out.size() - z.avail_out);
    } while (z.avail_out == 0);
  }
};

namespace {
bool endsWithGz(const std::string& p) { return p.size() >= 3 && p.compare(p.size() - 3, 3, ".gz") == 0; }
}  // namespace

Recorder::Recorder(const std::string& path) : impl_(std::make_unique<Impl>()), path_(path) {
  impl_->fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (impl_->fd < 0) throw common::Error(path + ": cannot create recording: " + std::strerror(errno));
  impl_->gz = endsWithGz(path);
  // windowBits 15 + 16: a gzip header and trailer (what MRPT's CFileGZInputStream reads).
  if (impl_->gz && deflateInit2(&impl_->z, 1, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY) != Z_OK)
    throw common::Error(path + ": cannot start gzip stream");
}

Recorder::~Recorder() {
  try {
    close();
  } catch (...) {
  }
}

void Recorder::write(const mrpt::obs::CObservation& obs) {
  if (impl_->fd < 0) throw common::Error(path_ + ": recording already closed");
  mrpt::io::CMemoryStream buf;
  auto arch = mrpt::serialization::archiveFrom(buf);
  arch << obs;
  const auto* data = static_cast<const unsigned char*>(buf.getRawBufferData());
  const std::size_t n = buf.getTotalBytesCount();
  if (impl_->gz)
    impl_->deflateWrite(path_, data, n, Z_FULL_FLUSH);
  else
    impl_->writeAll(path_, data, n);
  ++records_;
  bytes_ += n;
}

void Recorder::close() {
  if (impl_->fd < 0) return;
  if (impl_->gz) {
    impl_->deflateWrite(path_, nullptr, 0, Z_FINISH);
    deflateEnd(&impl_->z);
  }
  ::close(impl_->fd);
  impl_->fd = -1;
}

}  // namespace slamnav::live
