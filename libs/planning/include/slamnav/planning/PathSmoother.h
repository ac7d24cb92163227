// Any-angle shortcutting of a grid path: a run of path points is replaced by a
// straight segment only when the segment stays out of the inscribed zone and
// does not cost more (same step-cost model as A*) than the run it replaces, so
// smoothing never leaves free space nor pulls the path onto the walls.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "slamnav/config/Field.h"
#include "slamnav/planning/Costmap.h"

namespace slamnav::planning {

struct PathSmootherParams {
  double cost_weight = 1.0;          ///< use the planner's value
  double max_shortcut_m = 10.0;      ///< longest run one segment may replace
  double output_spacing_m = 0.05;    ///< resampling step of the result (0 = vertices only)
  bool allow_unknown = false;

  template <class V>
  void visit(V& v) {
    v.field("cost_weight", cost_weight, "step-cost weight, as the planner's", config::nonNegative());
    v.field("max_shortcut_m", max_shortcut_m, "longest run replaced by one segment", config::positive());
    v.field("output_spacing_m", output_spacing_m, "spacing of the returned points, 0 = vertices", config::nonNegative());
    v.field("allow_unknown", allow_unknown, "segments may cross unknown cells");
  }
  void validate() const {}
};

struct SmoothedPath {
  std::vector<Eigen::Vector2d> points;  ///< map frame, first/last = input first/last
  double length_m = 0;
  std::size_t vertices = 0;             ///< corners kept before resampling
};

SmoothedPath smoothPath(const std::vector<Eigen::Vector2d>& path_map, const Costmap& costmap,
                        const PathSmootherParams& p);

/// Cost of the straight segment a-b under the A* step-cost model (in cells), or
/// a negative value when some cell it crosses is impassable or off the map.
double segmentCost(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Costmap& costmap, double cost_weight,
                   bool allow_unknown);

}  // namespace slamnav::planning
