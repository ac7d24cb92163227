#include "slamnav/slam/WheelOdometryTracker.h"

namespace slamnav::slam {

void WheelOdometryTracker::addOdometry(double stamp_s, const common::Pose2& T_odom_base) {
  last_ = T_odom_base;
  last_stamp_s_ = stamp_s;
}

std::optional<common::Pose2> WheelOdometryTracker::atScan(double stamp_s,
                                                         const std::optional<common::Pose2>& own) const {
  if (own) return own;
  // An odometry pose older than max_age_s_ says nothing about the current motion.
  if (last_ && stamp_s - last_stamp_s_ <= max_age_s_) return last_;
  return std::nullopt;
}

}  // namespace slamnav::slam
