// The prior map as the localizer uses it: the centres of occupied cells as a
// point set with a k-d tree and normals (tracking ICP), the free cells (where
// a robot can be) and, built at the first relocalization, the likelihood
// field with its max-pyramid (global branch-and-bound search).
#pragma once

#include <memory>

#include "slamnav/navigation/LocalizerParams.h"
#include "slamnav/odometry/LikelihoodGrid.h"
#include "slamnav/odometry/MatchTarget.h"
#include "slamnav/planning/OccupancyGrid.h"

namespace slamnav::navigation {

class LocalizationMap {
 public:
  /// Throws common::InputError when the map has fewer than 20 occupied cells.
  LocalizationMap(const planning::OccupancyGrid& grid, const LocalizerParams& params);

  const odometry::MatchTarget& target() const { return *target_; }
  const planning::GridGeometry& geometry() const { return geometry_; }
  /// Known free (occupancy below 25 %) and inside the map.
  bool isFree(const Eigen::Vector2d& p_map) const;
  /// Lower and upper corner of the free space's bounding box.
  const Eigen::Vector2d& freeMin() const { return free_min_; }
  const Eigen::Vector2d& freeMax() const { return free_max_; }
  /// The relocalization likelihood grid (built on first use).
  const odometry::LikelihoodGrid& likelihood() const;

 private:
  LocalizerParams params_;
  planning::GridGeometry geometry_;
  std::vector<std::uint8_t> free_;
  Eigen::Vector2d free_min_, free_max_;
  std::unique_ptr<odometry::MatchTarget> target_;
  mutable std::unique_ptr<odometry::LikelihoodGrid> likelihood_;
};

}  // namespace slamnav::navigation
