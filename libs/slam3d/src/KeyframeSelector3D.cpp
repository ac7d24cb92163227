#include "slamnav/slam3d/KeyframeSelector3D.h"

#include <algorithm>
#include <cmath>

namespace slamnav::slam3d {

double KeyframeSelector3D::distanceThreshold(double speed_mps) const {
  if (!p_.speed_adaptive) return p_.distance_m;
  return std::clamp(std::abs(speed_mps) * p_.adaptive_time_s, p_.distance_m, p_.adaptive_max_m);
}

bool KeyframeSelector3D::decide(double stamp_s, const Eigen::Isometry3d& T_odom_base, double speed_mps) {
  bool key = !last_;
  if (last_) {
    const Eigen::Isometry3d d = last_->inverse() * T_odom_base;
    const double angle_deg = Eigen::AngleAxisd(d.linear()).angle() * 180.0 / M_PI;
    key = d.translation().norm() >= distanceThreshold(speed_mps) || angle_deg >= p_.angle_deg ||
          stamp_s - last_stamp_s_ >= p_.max_interval_s;
  }
  if (key) {
    last_ = T_odom_base;
    last_stamp_s_ = stamp_s;
  }
  return key;
}

}  // namespace slamnav::slam3d
