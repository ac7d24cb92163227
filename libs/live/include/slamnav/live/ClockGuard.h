// Per-device clock check for live data: a device stamp that goes back by more
// than a tolerance, or leaps ahead of the elapsed host time by more than a
// tolerance, is a clock jump. Policy rebase: from then on the device's stamps
// are shifted so that they continue from the last good stamp plus the elapsed
// host time (times the device's time scale); keep: stamps pass unchanged (the
// stream's stamp checks and late drops then apply). Pure: stamps in, verdicts out.
#pragma once

#include <optional>

namespace slamnav::live {

enum class ClockJumpPolicy { Rebase, Keep };

struct ClockGuardParams {
  ClockJumpPolicy policy = ClockJumpPolicy::Rebase;
  double backward_tolerance_s = 0.5;
  double forward_tolerance_s = 5.0;
  /// Device seconds per host second (1 for hardware; a replay's speed); 0 =
  /// unknown (replay as fast as possible): no forward check, rebase continues
  /// from the last stamp plus the typical period.
  double time_scale = 1.0;
};

struct ClockVerdict {
  double stamp_s = 0;  ///< stamp to use
  bool jump = false;   ///< a jump was detected at this sample
  double jump_s = 0;   ///< its size (device stamp minus expected)
};

class ClockGuard {
 public:
  explicit ClockGuard(const ClockGuardParams& p) : p_(p) {}

  ClockVerdict check(double device_stamp_s, double host_s);
  double offset_s() const { return offset_s_; }
  int jumps() const { return jumps_; }

 private:
  ClockGuardParams p_;
  std::optional<double> last_s_, last_host_s_;
  double offset_s_ = 0, period_s_ = 0;
  int jumps_ = 0;
};

}  // namespace slamnav::live
