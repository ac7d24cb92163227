#include "slamnav/odometry/KeyframeSelector.h"

#include <algorithm>
#include <cmath>

namespace slamnav::odometry {

std::string toString(KeyframeReason r) {
  switch (r) {
    case KeyframeReason::None: return "none";
    case KeyframeReason::First: return "first";
    case KeyframeReason::Distance: return "distance";
    case KeyframeReason::Angle: return "angle";
    case KeyframeReason::Time: return "time";
  }
  return "?";
}

double KeyframeSelector::distanceThreshold(double speed_mps) const {
  if (!params_.speed_adaptive) return params_.min_distance_m;
  return std::clamp(params_.speed_gain_s * std::abs(speed_mps), params_.min_distance_m, params_.max_distance_m);
}

KeyframeReason KeyframeSelector::check(const common::Pose2& T_odom_base, double stamp_s, double speed_mps) const {
  if (!last_) return KeyframeReason::First;
  const common::Pose2 d = common::between(last_->T_odom_base, T_odom_base);
  if (std::hypot(d.x, d.y) >= distanceThreshold(speed_mps)) return KeyframeReason::Distance;
  if (std::abs(d.yaw) >= params_.min_angle_deg * M_PI / 180.0) return KeyframeReason::Angle;
  if (params_.max_interval_s > 0 && stamp_s - last_->stamp_s >= params_.max_interval_s) return KeyframeReason::Time;
  return KeyframeReason::None;
}

KeyframeReason KeyframeSelector::update(const common::Pose2& T_odom_base, double stamp_s, double speed_mps) {
  const KeyframeReason r = check(T_odom_base, stamp_s, speed_mps);
  if (r != KeyframeReason::None) last_ = Last{T_odom_base, stamp_s};
  return r;
}

}  // namespace slamnav::odometry
