// Obstacle points (what CRobot2NavInterface::senseObstacles gives, base frame)
// turned back into a range scan from the base origin for the dynamic layer.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "slamnav/planning/LaserScan2.h"

namespace slamnav::navigation {

/// One ray per bearing bin with the nearest point's range. Bins without a point
/// get range 0 (invalid: neither marks nor clears), since a bin may be outside
/// the sensor's field of view or between its beams.
planning::LaserScan2 pseudoScan(const std::vector<Eigen::Vector2d>& points_base, const common::Pose2& T_map_base,
                                double stamp_s, int bins, double range_max_m);

}  // namespace slamnav::navigation
