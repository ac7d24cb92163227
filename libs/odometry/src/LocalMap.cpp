#include "slamnav/odometry/LocalMap.h"

#include <cmath>

#include "slamnav/odometry/ScanPreprocessor.h"

namespace slamnav::odometry {

void LocalMap::insert(const Points2& points_base, const common::Pose2& T_odom_base) {
  Scan s{T_odom_base, {}};
  s.points_odom.reserve(points_base.size());
  for (const auto& p : points_base) s.points_odom.push_back(T_odom_base * p);
  scans_.push_back(std::move(s));
  while (static_cast<int>(scans_.size()) > limits_.max_scans) scans_.pop_front();
  Points2 merged;
  for (const auto& sc : scans_) {
    const double d = std::hypot(sc.T_odom_base.x - T_odom_base.x, sc.T_odom_base.y - T_odom_base.y);
    if (d > limits_.radius_m) continue;
    for (const auto& p : sc.points_odom)
      if ((p - T_odom_base.translation()).norm() <= limits_.radius_m) merged.push_back(p);
  }
  target_ = std::make_shared<MatchTarget>(voxelDownsample(merged, limits_.voxel_m), limits_.normal_radius_m);
}

}  // namespace slamnav::odometry
