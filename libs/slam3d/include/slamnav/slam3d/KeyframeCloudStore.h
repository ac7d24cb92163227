// The keyframe clouds of the 3D pipeline (xyz floats, base frame), kept for
// loop verification and the final maps: the most recent `memory_keyframes` in
// memory, older ones spilled to one append-only temporary file (created in
// `spill_dir`, or $TMPDIR, and unlinked at once: nothing is left behind, the
// page cache holds what is read back) and read back on demand. Memory stays
// bounded by memory_keyframes clouds over any run length.
//   KeyframeCloudStore store(30);
//   std::size_t i = store.add(cloud.xyz);
//   Eigen::Matrix3Xf xyz = store.get(i);   // from memory or the file
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace slamnav::slam3d {

class KeyframeCloudStore {
 public:
  /// memory_keyframes = 0: everything stays in memory (no file).
  explicit KeyframeCloudStore(std::size_t memory_keyframes = 0, std::string spill_dir = "");
  ~KeyframeCloudStore();
  KeyframeCloudStore(const KeyframeCloudStore&) = delete;
  KeyframeCloudStore& operator=(const KeyframeCloudStore&) = delete;

  /// Appends a cloud; returns its index. Throws common::Error (naming the file) when spilling fails.
  std::size_t add(Eigen::Matrix3Xf xyz);
  /// The cloud at index i, bit-equal to what was added. Throws common::Error when the read fails.
  Eigen::Matrix3Xf get(std::size_t i) const;
  std::size_t size() const { return entries_.size(); }
  std::size_t points(std::size_t i) const { return std::size_t(entries_[i].cols); }
  std::size_t totalPoints() const { return total_points_; }
  std::size_t pointsInMemory() const { return memory_points_; }
  std::size_t spilledBytes() const { return std::size_t(file_end_); }
  /// The temporary file's path (already unlinked; empty before the first spill).
  const std::string& spillPath() const { return path_; }

 private:
  struct Entry {
    std::int64_t offset = -1;  ///< in the file, -1 while in memory
    Eigen::Index cols = 0;
    Eigen::Matrix3Xf xyz;      ///< empty once spilled
  };
  void spill(Entry& e);

  std::size_t memory_keyframes_;
  std::string spill_dir_, path_;
  std::vector<Entry> entries_;
  std::size_t next_to_spill_ = 0;
  std::size_t total_points_ = 0, memory_points_ = 0;
  int fd_ = -1;
  std::int64_t file_end_ = 0;
};

}  // namespace slamnav::slam3d
