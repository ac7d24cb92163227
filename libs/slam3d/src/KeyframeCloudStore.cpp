#include "slamnav/slam3d/KeyframeCloudStore.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>

#include "slamnav/common/Error.h"

namespace slamnav::slam3d {

KeyframeCloudStore::KeyframeCloudStore(std::size_t memory_keyframes, std::string spill_dir)
    : memory_keyframes_(memory_keyframes), spill_dir_(std::move(spill_dir)) {}

KeyframeCloudStore::~KeyframeCloudStore() {
  if (fd_ >= 0) ::close(fd_);
}

std::size_t KeyframeCloudStore::add(Eigen::Matrix3Xf xyz) {
  Entry e;
  e.cols = xyz.cols();
  e.xyz = std::move(xyz);
  total_points_ += std::size_t(e.cols);
  memory_points_ += std::size_t(e.cols);
  entries_.push_back(std::move(e));
  while (memory_keyframes_ > 0 && entries_.size() - next_to_spill_ > memory_keyframes_) spill(entries_[next_to_spill_++]);
  return entries_.size() - 1;
}

void KeyframeCloudStore::spill(Entry& e) {
  if (fd_ < 0) {
    std::string dir = spill_dir_;
    if (dir.empty()) {
      const char* t = std::getenv("TMPDIR");
      dir = t && *t ? t : "/tmp";
    }
    std::string templ = dir + "/slamnav-keyframes-XXXXXX";
    std::vector<char> buf(templ.begin(), templ.end());
    buf.push_back('\0');
    fd_ = ::mkstemp(buf.data());
    if (fd_ < 0) throw common::Error(templ + ": cannot create the keyframe cloud file: " + std::strerror(errno));
    path_ = buf.data();
    ::unlink(path_.c_str());  // the open descriptor keeps it; nothing is left behind
  }
  const std::size_t bytes = std::size_t(e.cols) * 3 * sizeof(float);
  const char* p = reinterpret_cast<const char*>(e.xyz.data());
  std::size_t done = 0;
  while (done < bytes) {
    const ssize_t n = ::pwrite(fd_, p + done, bytes - done, off_t(file_end_ + std::int64_t(done)));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw common::Error(path_ + ": cannot write a keyframe cloud: " + std::strerror(errno));
    done += std::size_t(n);
  }
  e.offset = file_end_;
  file_end_ += std::int64_t(bytes);
  memory_points_ -= std::size_t(e.cols);
  Eigen::Matrix3Xf().swap(e.xyz);  // frees the memory
}

Eigen::Matrix3Xf KeyframeCloudStore::get(std::size_t i) const {
  const Entry& e = entries_.at(i);
  if (e.offset < 0) return e.xyz;
  Eigen::Matrix3Xf out(3, e.cols);
  const std::size_t bytes = std::size_t(e.cols) * 3 * sizeof(float);
  char* p = reinterpret_cast<char*>(out.data());
  std::size_t done = 0;
  while (done < bytes) {
    const ssize_t n = ::pread(fd_, p + done, bytes - done, off_t(e.offset + std::int64_t(done)));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw common::Error(path_ + ": cannot read keyframe cloud " + std::to_string(i) + " back: " +
                                    (n == 0 ? std::string("short file") : std::strerror(errno)));
    done += std::size_t(n);
  }
  return out;
}

}  // namespace slamnav::slam3d
