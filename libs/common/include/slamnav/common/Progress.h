// Progress line for long jobs: done/total, rate and ETA, redrawn on stderr at
// most a few times per second. Pure bookkeeping is separated from printing so
// that it can be tested.
#pragma once

#include <chrono>
#include <cstdint>
#include <ostream>
#include <string>

namespace slamnav::common {

class Progress {
 public:
  /// `total_units` may be 0 when unknown (then no ETA); `unit` names what is counted.
  Progress(std::string what, double total_units, std::string unit, std::ostream* out);
  ~Progress();

  /// Report the absolute amount done and the number of items (e.g. records) seen.
  void update(double done_units, std::uint64_t items);
  /// Print the final line (called by the destructor if not called).
  void finish();

  /// "12.3 %  4500 items  812.0 items/s  ETA 0:00:07"
  std::string line() const;
  double elapsedSeconds() const;

 private:
  std::string what_, unit_;
  double total_;
  double done_ = 0;
  std::uint64_t items_ = 0;
  std::ostream* out_;
  bool finished_ = false;
  std::chrono::steady_clock::time_point start_, last_print_;
};

/// h:mm:ss
std::string formatDuration(double seconds);

}  // namespace slamnav::common
