#include "slamnav/io/TextFile.h"

#include <zlib.h>

#include <algorithm>
#include <cstdio>
#include <sys/stat.h>

#include "slamnav/common/Error.h"

namespace slamnav::io {

using common::InputError;

namespace {
std::uint64_t fileSize(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 ? static_cast<std::uint64_t>(st.st_size) : 0;
}

gzFile openOrThrow(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) throw InputError(path, InputError::kNoRecord, "no such file");
  if (S_ISDIR(st.st_mode)) throw InputError(path, InputError::kNoRecord, "is a directory, not a file");
  gzFile f = gzopen(path.c_str(), "rb");
  if (!f) throw InputError(path, InputError::kNoRecord, "cannot open for reading");
  gzbuffer(f, 1 << 17);
  return f;
}

/// zlib's message without the "path: " it starts with.
std::string zlibMessage(gzFile f, const std::string& path, int& err) {
  std::string msg = gzerror(f, &err);
  if (msg.compare(0, path.size() + 2, path + ": ") == 0) msg = msg.substr(path.size() + 2);
  return msg;
}

void throwIfCorrupt(gzFile f, const std::string& path, std::size_t record) {
  int err = Z_OK;
  const std::string msg = zlibMessage(f, path, err);
  if (err != Z_OK && err != Z_STREAM_END)
    throw common::TruncatedInputError(path, record, "corrupt or cut compressed data: " + msg);
}
}  // namespace

bool isGzipFile(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return false;
  unsigned char m[2] = {0, 0};
  const std::size_t n = std::fread(m, 1, 2, f);
  std::fclose(f);
  return n == 2 && m[0] == 0x1f && m[1] == 0x8b;
}

std::string readTextFile(const std::string& path) {
  gzFile f = openOrThrow(path);
  std::string out;
  char buf[1 << 16];
  int n = 0;
  while ((n = gzread(f, buf, sizeof buf)) > 0) out.append(buf, static_cast<std::size_t>(n));
  int err = Z_OK;
  const std::string msg = zlibMessage(f, path, err);
  gzclose(f);
  if (n < 0 || (err != Z_OK && err != Z_STREAM_END))
    throw common::TruncatedInputError(path, InputError::kNoRecord, "corrupt or cut compressed data: " + msg);
  return out;
}

struct LineReader::Impl {
  gzFile file = nullptr;
  std::uint64_t size = 0;
  ~Impl() {
    if (file) gzclose(file);
  }
};

LineReader::LineReader(const std::string& path) : impl_(std::make_unique<Impl>()), path_(path) {
  impl_->file = openOrThrow(path);
  impl_->size = fileSize(path);
}

LineReader::~LineReader() = default;

const std::string* LineReader::next() {
  line_.clear();
  char buf[8192];
  bool got = false;
  while (gzgets(impl_->file, buf, sizeof buf) != nullptr) {
    got = true;
    line_ += buf;
    if (!line_.empty() && line_.back() == '\n') break;
  }
  if (!got) {
    throwIfCorrupt(impl_->file, path_, line_number_ + 1);
    return nullptr;
  }
  ++line_number_;
  terminated_ = !line_.empty() && line_.back() == '\n';
  if (!terminated_) throwIfCorrupt(impl_->file, path_, line_number_);
  while (!line_.empty() && (line_.back() == '\n' || line_.back() == '\r')) line_.pop_back();
  return &line_;
}

double LineReader::fractionRead() const {
  if (impl_->size == 0) return 0.0;
  const auto pos = static_cast<double>(gzoffset(impl_->file));
  return std::min(1.0, std::max(0.0, pos / static_cast<double>(impl_->size)));
}

}  // namespace slamnav::io
