#include "slamnav/navigation/PseudoScan.h"

#include <cmath>

namespace slamnav::navigation {

planning::LaserScan2 pseudoScan(const std::vector<Eigen::Vector2d>& points_base, const common::Pose2& T_map_base,
                                double stamp_s, int bins, double range_max_m) {
  planning::LaserScan2 s;
  s.T_map_laser = T_map_base;
  s.stamp_s = stamp_s;
  s.angle_increment_rad = 2 * M_PI / bins;
  s.angle_min_rad = -M_PI + 0.5 * s.angle_increment_rad;
  s.range_min_m = 0.01;
  s.range_max_m = range_max_m;
  s.ranges_m.assign(bins, 0.0f);
  for (const auto& p : points_base) {
    const double r = p.norm();
    if (r < s.range_min_m || r >= range_max_m) continue;
    int k = static_cast<int>(std::floor((std::atan2(p.y(), p.x()) + M_PI) / s.angle_increment_rad));
    k = (k % bins + bins) % bins;
    float& cell = s.ranges_m[k];
    if (cell == 0.0f || r < cell) cell = static_cast<float>(r);
  }
  return s;
}

}  // namespace slamnav::navigation
