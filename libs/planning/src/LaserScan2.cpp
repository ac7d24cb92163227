// Scan echoes as points.
#include "slamnav/planning/LaserScan2.h"

#include <cmath>

namespace slamnav::planning {

std::vector<Eigen::Vector2d> echoPoints(const LaserScan2& scan, const common::Pose2& T_f_laser) {
  std::vector<Eigen::Vector2d> out;
  out.reserve(scan.ranges_m.size());
  for (std::size_t k = 0; k < scan.ranges_m.size(); ++k) {
    const double r = scan.ranges_m[k];
    if (!std::isfinite(r) || r < scan.range_min_m || r >= scan.range_max_m) continue;
    const double a = scan.angle_min_rad + k * scan.angle_increment_rad;
    out.push_back(T_f_laser * Eigen::Vector2d(r * std::cos(a), r * std::sin(a)));
  }
  return out;
}

}  // namespace slamnav::planning
