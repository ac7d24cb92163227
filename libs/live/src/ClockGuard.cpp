#include "slamnav/live/ClockGuard.h"

#include <algorithm>

namespace slamnav::live {

ClockVerdict ClockGuard::check(double device_stamp_s, double host_s) {
  ClockVerdict v;
  double stamp = device_stamp_s + offset_s_;
  if (last_s_) {
    const double host_dt = std::max(0.0, host_s - *last_host_s_);
    const double step = stamp - *last_s_;
    const bool back = step < -p_.backward_tolerance_s;
    const bool ahead = p_.time_scale > 0 && step > host_dt * p_.time_scale + p_.forward_tolerance_s;
    if (back || ahead) {
      ++jumps_;
      v.jump = true;
      const double expected = *last_s_ + (p_.time_scale > 0 ? host_dt * p_.time_scale : period_s_);
      v.jump_s = stamp - expected;
      if (p_.policy == ClockJumpPolicy::Rebase) {
        offset_s_ -= v.jump_s;
        stamp = expected;
      }
    } else if (step > 0 && (period_s_ == 0 || step < 3 * period_s_)) {  // gaps do not count
      period_s_ = period_s_ == 0 ? step : 0.9 * period_s_ + 0.1 * step;
    }
  }
  // With keep, the reference follows the device so that one jump is counted once.
  last_s_ = stamp;
  last_host_s_ = host_s;
  v.stamp_s = stamp;
  return v;
}

}  // namespace slamnav::live
