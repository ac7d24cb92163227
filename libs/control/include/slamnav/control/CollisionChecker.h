// Is the robot in contact at a pose? Checks the costmap (inscribed/lethal
// cells, exact footprint edges for polygons) and the raw scan points of this
// cycle (obstacles the costmap has not absorbed yet, e.g. below its resolution).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "slamnav/common/Pose2.h"
#include "slamnav/control/Trajectory.h"
#include "slamnav/planning/Costmap.h"
#include "slamnav/planning/Footprint.h"

namespace slamnav::control {

class CollisionChecker {
 public:
  /// scan_points_base: obstacle points in the base frame at T_map_base_now.
  /// The costmap and footprint must outlive the checker.
  /// exact_footprint: contact only when a lethal cell is under the true
  /// footprint (the inscribed band of the costmap is ignored): the escape check
  /// for a robot that has drifted into the planner's margin (a doorway).
  CollisionChecker(const planning::Costmap& costmap, const planning::Footprint& footprint,
                   const common::Pose2& T_map_base_now, const std::vector<Eigen::Vector2d>& scan_points_base,
                   double scan_margin_m, bool exact_footprint = false);

  bool collides(const common::Pose2& T_map_base) const;
  /// Index of the first colliding pose of the trajectory, or -1.
  int firstCollision(const Trajectory& t) const;

 private:
  bool costmapCollides(const common::Pose2& T_map_base) const;
  bool scanCollides(const common::Pose2& T_map_base) const;
  bool lethalUnderFootprint(const common::Pose2& T_map_base) const;

  const planning::Costmap& costmap_;
  const planning::Footprint& footprint_;
  common::Pose2 T_base_map_now_;
  double margin_m_;
  double reach_m_;  ///< circumscribed radius + margin
  bool exact_ = false;
  std::uint8_t polygon_check_cost_;  ///< centre cost from which polygon edges are checked
  // Scan points bucketed on a square grid of reach_m_ cells in the base frame "now".
  Eigen::Vector2d bucket_origin_;
  int bucket_w_ = 0, bucket_h_ = 0;
  std::vector<std::vector<Eigen::Vector2d>> buckets_;
};

}  // namespace slamnav::control
