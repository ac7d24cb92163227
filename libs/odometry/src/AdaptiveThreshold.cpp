#include "slamnav/odometry/AdaptiveThreshold.h"

#include <algorithm>
#include <cmath>

namespace slamnav::odometry {

double AdaptiveThreshold::modelError(const common::Pose2& d) const {
  return 2.0 * range_m_ * std::sin(std::abs(d.yaw) / 2.0) + std::hypot(d.x, d.y);
}

void AdaptiveThreshold::update(const common::Pose2& deviation, double motion_m) {
  if (motion_m < min_motion_m_) return;
  const double e = modelError(deviation);
  sse_ += e * e;
  ++samples_;
}

double AdaptiveThreshold::sigma() const {
  if (samples_ == 0) return initial_m_ / 3.0;
  return std::sqrt(sse_ / double(samples_));
}

double AdaptiveThreshold::pairingDistance() const { return std::clamp(3.0 * sigma(), min_m_, max_m_); }

}  // namespace slamnav::odometry
