// Where the device threads leave their observations: one bounded queue per
// device behind one lock, with a condition the merging reader waits on.
// Full queue: hardware devices drop their oldest observation (counted), replay
// devices wait for room (backpressure, nothing lost).
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <memory>
#include <mutex>
#include <vector>

namespace mrpt::obs {
class CObservation;
}

namespace slamnav::live {

struct Sample {
  std::shared_ptr<mrpt::obs::CObservation> obs;
  double stamp_s = 0;  ///< after the device's clock check (also written into obs)
  double host_s = 0;   ///< host clock at arrival
};

class Inbox {
 public:
  Inbox(std::size_t devices, std::size_t capacity) : queues_(devices), dropped_(devices, 0), capacity_(capacity) {}

  void push(std::size_t device, Sample s, bool wait_when_full) {
    std::unique_lock<std::mutex> lock(mutex_);
    if (wait_when_full) room_.wait(lock, [&] { return queues_[device].size() < capacity_ || closed_; });
    if (closed_) return;
    if (queues_[device].size() >= capacity_) {
      queues_[device].pop_front();
      ++dropped_[device];
    }
    queues_[device].push_back(std::move(s));
    data_.notify_all();
  }
  /// Wake the reader (a device changed state).
  void poke() {
    std::lock_guard<std::mutex> lock(mutex_);
    data_.notify_all();
  }
  /// Unblock every waiting producer for good.
  void close() {
    std::lock_guard<std::mutex> lock(mutex_);
    closed_ = true;
    room_.notify_all();
    data_.notify_all();
  }

  using Lock = std::unique_lock<std::mutex>;
  using Queues = std::vector<std::deque<Sample>>;
  /// The reader's access: lock, look at / pop from the queues, wait for news.
  Lock lock() { return Lock(mutex_); }
  Queues& queues(const Lock&) { return queues_; }
  void tookSome(const Lock&) { room_.notify_all(); }
  /// Until a push or poke, or `until`.
  void waitUntil(Lock& lock, std::chrono::steady_clock::time_point until) { data_.wait_until(lock, until); }

  std::size_t dropped(std::size_t device) const {
    std::lock_guard<std::mutex> lock(mutex_);
    return dropped_[device];
  }

 private:
  mutable std::mutex mutex_;
  std::condition_variable data_, room_;
  std::vector<std::deque<Sample>> queues_;
  std::vector<std::size_t> dropped_;
  std::size_t capacity_;
  bool closed_ = false;
};

}  // namespace slamnav::live
