// Exact monotone priority queue for A* with a consistent heuristic: entries
// are binned by floor(f / width) in a ring of buckets; only the current bucket
// is kept as a binary heap. Pops come out in exact (f, tie-break) order as
// long as no key pushed is below the last popped key (true for consistent
// heuristics; float round-off below it is clamped into the current bucket).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace slamnav::planning::detail {

template <class Entry>  // Entry: .f (double) and operator< (heap order: "a < b" = a pops after b)
class BucketQueue {
 public:
  /// max_step: largest f increase of one push over the last popped f.
  void reset(double bucket_width, double max_step) {
    width_ = bucket_width;
    const std::size_t ring = static_cast<std::size_t>(std::ceil(max_step / bucket_width)) + 2;
    if (ring_.size() != ring) ring_.assign(ring, {});
    for (auto& b : ring_) b.clear();
    current_ = 0, size_ = 0;
  }
  bool empty() const { return size_ == 0; }

  void push(const Entry& e) {
    const std::int64_t key = std::max(current_, static_cast<std::int64_t>(std::floor(e.f / width_)));
    auto& b = ring_[static_cast<std::size_t>(key) % ring_.size()];
    b.push_back(e);
    if (key == current_) std::push_heap(b.begin(), b.end());
    ++size_;
  }

  Entry pop() {
    auto* b = &ring_[static_cast<std::size_t>(current_) % ring_.size()];
    while (b->empty()) {  // advance to the next non-empty bucket and heapify it
      ++current_;
      b = &ring_[static_cast<std::size_t>(current_) % ring_.size()];
      std::make_heap(b->begin(), b->end());
    }
    std::pop_heap(b->begin(), b->end());
    const Entry e = b->back();
    b->pop_back();
    --size_;
    return e;
  }

 private:
  std::vector<std::vector<Entry>> ring_;
  double width_ = 1.0;
  std::int64_t current_ = 0;
  std::size_t size_ = 0;
};

}  // namespace slamnav::planning::detail
