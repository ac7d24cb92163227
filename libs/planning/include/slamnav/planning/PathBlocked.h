// Replanning trigger: does the current path now cross the inscribed zone or a
// lethal cell of a (fresher) costmap?
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "slamnav/planning/Costmap.h"

namespace slamnav::planning {

/// Index of the first segment [i, i+1] (from from_index on) that crosses a cell
/// with cost >= kInscribed (unknown counts unless allow_unknown), or nullopt.
std::optional<std::size_t> firstBlockedSegment(const std::vector<Eigen::Vector2d>& path_map, const Costmap& costmap,
                                               std::size_t from_index = 0, bool allow_unknown = false);

inline bool isPathBlocked(const std::vector<Eigen::Vector2d>& path_map, const Costmap& costmap,
                          std::size_t from_index = 0, bool allow_unknown = false) {
  return firstBlockedSegment(path_map, costmap, from_index, allow_unknown).has_value();
}

}  // namespace slamnav::planning
