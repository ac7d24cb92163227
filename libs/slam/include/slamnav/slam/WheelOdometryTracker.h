// Wheel odometry at a scan's stamp: scans that carry their own odometry pose
// (CARMEN FLASER) use it; otherwise the latest odometry measurement not later
// than the scan, extrapolated by nothing (a stale pose only slows the prior).
#pragma once

#include <optional>

#include "slamnav/common/Pose2.h"

namespace slamnav::slam {

class WheelOdometryTracker {
 public:
  /// An odometry measurement (pose of the base in the odometry frame).
  void addOdometry(double stamp_s, const common::Pose2& T_odom_base);
  /// The pose to use for a scan at `stamp_s`; `own` is the scan's own odometry, when it has one.
  std::optional<common::Pose2> atScan(double stamp_s, const std::optional<common::Pose2>& own) const;

 private:
  std::optional<common::Pose2> last_;
  double last_stamp_s_ = 0;
  double max_age_s_ = 1.0;
};

}  // namespace slamnav::slam
