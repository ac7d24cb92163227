// A rolling window of a large costmap around the robot (Nav2's local costmap):
// the controller and the dynamic layer then touch a few thousand cells per
// cycle instead of the whole map. Cells stay aligned with the source grid.
#pragma once

#include <Eigen/Core>

#include "slamnav/planning/Costmap.h"

namespace slamnav::planning {

/// The size_m x size_m square of `map` centred (to the cell) on centre_map;
/// cells outside `map` are lethal. Metadata (radii, circumscribed cost) is kept.
Costmap extractWindow(const Costmap& map, const Eigen::Vector2d& centre_map, double size_m);

/// Offset in cells of `window`'s origin within `map`'s grid; throws std::invalid_argument
/// when the two grids are not aligned (different resolution or a fractional offset).
Eigen::Vector2i windowOffset(const GridGeometry& map, const GridGeometry& window);

}  // namespace slamnav::planning
