// A planar range scan placed in the map frame, as the dynamic layer consumes it.
#pragma once

#include <vector>

#include "slamnav/common/Pose2.h"

namespace slamnav::planning {

struct LaserScan2 {
  common::Pose2 T_map_laser;  ///< sensor pose at the scan time
  double stamp_s = 0;
  double angle_min_rad = 0;        ///< bearing of ranges[0] in the laser frame
  double angle_increment_rad = 0;  ///< bearing step between consecutive rays
  double range_min_m = 0.05;       ///< shorter returns are invalid (ignored)
  double range_max_m = 30.0;       ///< returns at or beyond this are "no echo"
  std::vector<float> ranges_m;     ///< NaN/inf/>= range_max = no echo: clears only
};

/// Echo points (valid ranges in [range_min, range_max)) in frame f, given the
/// laser pose in f, e.g. T_base_laser for the controller's raw-scan check.
std::vector<Eigen::Vector2d> echoPoints(const LaserScan2& scan, const common::Pose2& T_f_laser);

}  // namespace slamnav::planning
