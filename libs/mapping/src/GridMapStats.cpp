#include "slamnav/mapping/GridMapStats.h"

#include <mrpt/maps/COccupancyGridMap2D.h>

namespace slamnav::mapping {

CellClass classifyCell(double p_free, const OccupancyThresholds& t) {
  const double p_occupied = 1.0 - p_free;
  if (p_occupied > t.occupied) return CellClass::Occupied;
  if (p_occupied < t.free) return CellClass::Free;
  return CellClass::Unknown;
}

GridMapStats gridMapStats(const mrpt::maps::COccupancyGridMap2D& grid, const OccupancyThresholds& t) {
  GridMapStats s;
  s.size_x = grid.getSizeX();
  s.size_y = grid.getSizeY();
  s.resolution_m = grid.getResolution();
  s.x_min_m = grid.getXMin();
  s.y_min_m = grid.getYMin();
  for (std::size_t cy = 0; cy < s.size_y; ++cy)
    for (std::size_t cx = 0; cx < s.size_x; ++cx) switch (classifyCell(grid.getCell(int(cx), int(cy)), t)) {
        case CellClass::Occupied: ++s.occupied; break;
        case CellClass::Free: ++s.free; break;
        case CellClass::Unknown: ++s.unknown; break;
      }
  return s;
}

}  // namespace slamnav::mapping
