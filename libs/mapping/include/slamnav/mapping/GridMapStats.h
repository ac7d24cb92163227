// Cell counts of an occupancy grid classified with the ROS thresholds.
#pragma once

#include <cstddef>

#include "slamnav/mapping/GridMapParams.h"

namespace mrpt::maps {
class COccupancyGridMap2D;
}

namespace slamnav::mapping {

enum class CellClass { Free, Occupied, Unknown };

/// Classify a cell from its MRPT value p(free).
CellClass classifyCell(double p_free, const OccupancyThresholds& t = {});

struct GridMapStats {
  std::size_t size_x = 0, size_y = 0;
  double resolution_m = 0, x_min_m = 0, y_min_m = 0;
  std::size_t occupied = 0, free = 0, unknown = 0;
  double knownAreaM2() const { return double(occupied + free) * resolution_m * resolution_m; }
};

GridMapStats gridMapStats(const mrpt::maps::COccupancyGridMap2D& grid, const OccupancyThresholds& t = {});

}  // namespace slamnav::mapping
