// Travel distance to a goal over the costmap: 8-connected Dijkstra from the
// goal cell through cells the robot centre may occupy (cheaper than
// kInscribed; unknown only when allowed), limited to a box (e.g. around the
// planned path) so a replan on a large map stays cheap. The DWA goal critic
// reads it instead of the straight-line distance, so a rollout that ends
// behind an obstacle corner is not mistaken for progress.
#pragma once

#include <limits>
#include <vector>

#include "slamnav/planning/Costmap.h"

namespace slamnav::planning {

struct GridDistanceField {
  GridGeometry geometry;
  std::vector<float> distance_m;  ///< +inf: unreachable or outside the box

  bool empty() const { return distance_m.empty(); }
  /// +inf outside the grid or unreachable.
  double at(const Eigen::Vector2d& p_map) const {
    const Eigen::Vector2i c = geometry.worldToCell(p_map);
    if (empty() || !geometry.inBounds(c)) return std::numeric_limits<double>::infinity();
    return distance_m[geometry.index(c)];
  }
};

/// `box_min`/`box_max`: map-frame corners of the region searched.
GridDistanceField distanceFromGoal(const Costmap& costmap, const Eigen::Vector2d& goal_map, bool allow_unknown,
                                   const Eigen::Vector2d& box_min, const Eigen::Vector2d& box_max);

}  // namespace slamnav::planning
