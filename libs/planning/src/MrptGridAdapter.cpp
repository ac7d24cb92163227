// OccupancyGrid <-> mrpt::maps::COccupancyGridMap2D.
#include "slamnav/planning/MrptGridAdapter.h"

#include <cmath>
#include <mrpt/maps/COccupancyGridMap2D.h>

namespace slamnav::planning {

OccupancyGrid fromMrpt(const mrpt::maps::COccupancyGridMap2D& map) {
  GridGeometry g;
  g.width = static_cast<int>(map.getSizeX());
  g.height = static_cast<int>(map.getSizeY());
  g.resolution_m = map.getResolution();
  g.origin_x_m = map.getXMin();
  g.origin_y_m = map.getYMin();
  OccupancyGrid out(g, OccupancyGrid::kUnknown);
  for (int y = 0; y < g.height; ++y)
    for (int x = 0; x < g.width; ++x) {
      const float p_occ = 1.0f - map.getCell(x, y);  // MRPT cells hold the *free* probability
      out.at(x, y) = (p_occ > 0.45f && p_occ < 0.55f) ? OccupancyGrid::kUnknown
                                                       : static_cast<std::int8_t>(std::lround(100.0f * p_occ));
    }
  return out;
}

void toMrpt(const OccupancyGrid& grid, mrpt::maps::COccupancyGridMap2D& out) {
  const GridGeometry& g = grid.geometry;
  out.setSize(g.origin_x_m, g.origin_x_m + g.width * g.resolution_m, g.origin_y_m,
              g.origin_y_m + g.height * g.resolution_m, g.resolution_m, 0.5f);
  for (int y = 0; y < g.height; ++y)
    for (int x = 0; x < g.width; ++x) {
      const int v = grid.at(x, y);
      out.setCell(x, y, v < 0 ? 0.5f : 1.0f - v / 100.0f);
    }
}

}  // namespace slamnav::planning
