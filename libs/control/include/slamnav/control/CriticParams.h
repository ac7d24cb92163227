// Which critics score DWA trajectories, their weights (seed 001 §4.2: goal 0.4,
// clearance 0.3, speed 0.2, smoothness 0.1) and their own settings.
#pragma once

#include <string>

#include "slamnav/config/Field.h"

namespace slamnav::control {

struct CriticParams {
  std::string critics = "goal_distance path_distance clearance speed smoothness";
  double goal_distance_weight = 0.4;  ///< seed
  double path_distance_weight = 0.3;  ///< not in the seed: keeps the robot on the global path
  double clearance_weight = 0.3;      ///< seed
  double speed_weight = 0.2;          ///< seed
  double smoothness_weight = 0.1;     ///< seed
  double lookahead_m = 1.5;           ///< carrot distance along the path (>= max_v * sim_time)
  double path_distance_scale_m = 0.5; ///< path offset that costs 1
  /// The goal critic measures from this far ahead of the rollout's end, so
  /// facing the carrot scores better (DWB's forward_point_distance).
  double forward_point_m = 0.3;
  /// Goal critic distance: "grid" (travel distance over the costmap from the
  /// navigator's distance field) or "euclidean" (straight line to the carrot).
  std::string goal_distance_metric = "grid";

  template <class V>
  void visit(V& v) {
    v.field("critics", critics, "space-separated critic names, scored in this order");
    v.field("goal_distance_weight", goal_distance_weight, "weight of the carrot distance", config::nonNegative());
    v.field("path_distance_weight", path_distance_weight, "weight of the path offset", config::nonNegative());
    v.field("clearance_weight", clearance_weight, "weight of the costmap cost along the rollout", config::nonNegative());
    v.field("speed_weight", speed_weight, "weight of driving slower than max_v", config::nonNegative());
    v.field("smoothness_weight", smoothness_weight, "weight of command changes", config::nonNegative());
    v.field("lookahead_m", lookahead_m, "carrot distance along the path", config::positive());
    v.field("path_distance_scale_m", path_distance_scale_m, "path offset costing 1", config::positive());
    v.field("forward_point_m", forward_point_m, "goal critic point ahead of the rollout end", config::nonNegative());
    v.field("goal_distance_metric", goal_distance_metric, "goal critic distance: grid (over the costmap) | euclidean",
            config::Choices{{"grid", "euclidean"}});
  }
  void validate() const;  ///< every name in `critics` must be known
};

}  // namespace slamnav::control
