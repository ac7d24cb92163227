// Flat open-addressing index VoxelKey -> slot (linear probing, power-of-two
// capacity, backward-shift erase): one cache line per lookup in the common case,
// where a node-based hash map walks bucket array -> node -> node.
#pragma once

#include <cstdint>
#include <vector>

namespace slamnav::odometry3d {

struct VoxelKey {
  std::int32_t x = 0, y = 0, z = 0;
  bool operator==(const VoxelKey& o) const { return x == o.x && y == o.y && z == o.z; }
};

class VoxelSlotTable {
 public:
  static constexpr std::uint32_t kNone = 0xffffffffu;

  /// The slot stored for k, or kNone.
  std::uint32_t find(const VoxelKey& k) const {
    if (entries_.empty()) return kNone;
    for (std::size_t i = home(k);; i = (i + 1) & mask_) {
      const Entry& e = entries_[i];
      if (e.slot == kNone) return kNone;
      if (e.key == k) return e.slot;
    }
  }
  /// Store slot for k (k must be absent; slot != kNone).
  void insert(const VoxelKey& k, std::uint32_t slot);
  /// Remove k (no-op when absent).
  void erase(const VoxelKey& k);
  std::size_t size() const { return size_; }
  void reserve(std::size_t n);

 private:
  struct Entry {
    VoxelKey key;
    std::uint32_t slot = kNone;
  };
  std::size_t home(const VoxelKey& k) const {
    std::uint64_t h = std::uint64_t(std::uint32_t(k.x)) * 0x9E3779B97F4A7C15ull;
    h ^= std::uint64_t(std::uint32_t(k.y)) * 0xC2B2AE3D27D4EB4Full;
    h ^= std::uint64_t(std::uint32_t(k.z)) * 0x165667B19E3779F9ull;
    return std::size_t(h ^ (h >> 29)) & mask_;
  }
  void rebuild(std::size_t capacity);

  std::vector<Entry> entries_;
  std::size_t mask_ = 0, size_ = 0;
};

}  // namespace slamnav::odometry3d
