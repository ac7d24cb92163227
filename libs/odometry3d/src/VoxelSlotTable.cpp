#include "slamnav/odometry3d/VoxelSlotTable.h"

namespace slamnav::odometry3d {

void VoxelSlotTable::rebuild(std::size_t capacity) {
  std::vector<Entry> old;
  old.swap(entries_);
  entries_.assign(capacity, Entry{});
  mask_ = capacity - 1;
  size_ = 0;
  for (const Entry& e : old)
    if (e.slot != kNone) insert(e.key, e.slot);
}

void VoxelSlotTable::reserve(std::size_t n) {
  std::size_t cap = 16;
  while (cap < 2 * n) cap *= 2;  // load <= 1/2
  if (cap > entries_.size()) rebuild(cap);
}

void VoxelSlotTable::insert(const VoxelKey& k, std::uint32_t slot) {
  if (2 * (size_ + 1) > entries_.size()) rebuild(entries_.empty() ? 16 : 2 * entries_.size());
  std::size_t i = home(k);
  while (entries_[i].slot != kNone) i = (i + 1) & mask_;
  entries_[i] = Entry{k, slot};
  ++size_;
}

void VoxelSlotTable::erase(const VoxelKey& k) {
  if (entries_.empty()) return;
  std::size_t i = home(k);
  while (true) {
    if (entries_[i].slot == kNone) return;
    if (entries_[i].key == k) break;
    i = (i + 1) & mask_;
  }
  // Backward shift: pull later members of the probe run into the hole when their
  // home position does not lie cyclically in (hole, their position].
  for (std::size_t j = (i + 1) & mask_; entries_[j].slot != kNone; j = (j + 1) & mask_) {
    const std::size_t h = home(entries_[j].key);
    const bool stays = (i <= j) ? (i < h && h <= j) : (i < h || h <= j);
    if (stays) continue;
    entries_[i] = entries_[j];
    i = j;
  }
  entries_[i] = Entry{};
  --size_;
}

}  // namespace slamnav::odometry3d
