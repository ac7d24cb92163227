// Bounded-latency time reordering: items are held until the newest stamp seen
// is `window_s` ahead of them, then released oldest first (ties in arrival
// order). An item older than the last released one is late.
#pragma once

#include <cstddef>
#include <limits>
#include <map>
#include <optional>
#include <utility>

namespace slamnav::io {

template <class T>
class ReorderBuffer {
 public:
  explicit ReorderBuffer(double window_s) : window_s_(window_s) {}

  /// True when an item stamped `stamp_s` can no longer be delivered in order.
  bool isLate(double stamp_s) const { return stamp_s < last_released_s_; }

  void push(double stamp_s, T item) {
    if (stamp_s > newest_s_) newest_s_ = stamp_s;
    items_.emplace_hint(items_.upper_bound(stamp_s), stamp_s, std::move(item));
  }

  /// The oldest item once the window has passed it.
  std::optional<T> popReady() {
    if (items_.empty() || newest_s_ - items_.begin()->first < window_s_) return std::nullopt;
    return popOldest();
  }

  /// The oldest item regardless of the window (at end of input).
  std::optional<T> popOldest() {
    if (items_.empty()) return std::nullopt;
    auto it = items_.begin();
    last_released_s_ = it->first;
    T item = std::move(it->second);
    items_.erase(it);
    return item;
  }

  bool empty() const { return items_.empty(); }
  std::size_t size() const { return items_.size(); }
  double newestStamp() const { return newest_s_; }
  /// Held items in time order (stamp, item).
  const std::multimap<double, T>& items() const { return items_; }

 private:
  double window_s_;
  double newest_s_ = -std::numeric_limits<double>::infinity();
  double last_released_s_ = -std::numeric_limits<double>::infinity();
  std::multimap<double, T> items_;
};

}  // namespace slamnav::io
