// A plain occupancy grid (ROS nav_msgs convention): 0..100 = occupancy
// percent, -1 = unknown. The input of the costmap; no MRPT types here.
#pragma once

#include <cstdint>
#include <vector>

#include "slamnav/planning/GridGeometry.h"

namespace slamnav::planning {

struct OccupancyGrid {
  static constexpr std::int8_t kUnknown = -1;
  static constexpr std::int8_t kFree = 0;
  static constexpr std::int8_t kOccupied = 100;

  GridGeometry geometry;
  std::vector<std::int8_t> cells;  ///< row-major, y up: cells[cy * width + cx]

  OccupancyGrid() = default;
  OccupancyGrid(const GridGeometry& g, std::int8_t fill) : geometry(g), cells(g.cellCount(), fill) {}

  std::int8_t at(int cx, int cy) const { return cells[geometry.index(cx, cy)]; }
  std::int8_t& at(int cx, int cy) { return cells[geometry.index(cx, cy)]; }
};

}  // namespace slamnav::planning
