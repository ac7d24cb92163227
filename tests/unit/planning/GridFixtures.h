// Tiny grids built inline for the planning tests.
#pragma once

#include <random>
#include <string>
#include <vector>

#include "slamnav/planning/OccupancyGrid.h"

namespace slamnav::planning::fixtures {

inline GridGeometry geometry(int w, int h, double res = 0.05) {
  GridGeometry g;
  g.width = w, g.height = h, g.resolution_m = res;
  return g;
}

/// Rows top (high y) to bottom; '#' occupied, '?' unknown, anything else free.
inline OccupancyGrid gridFromAscii(const std::vector<std::string>& rows, double res = 0.05) {
  OccupancyGrid g(geometry(static_cast<int>(rows[0].size()), static_cast<int>(rows.size()), res), 0);
  for (int r = 0; r < g.geometry.height; ++r)
    for (int x = 0; x < g.geometry.width; ++x) {
      const char c = rows[r][x];
      g.at(x, g.geometry.height - 1 - r) = c == '#' ? OccupancyGrid::kOccupied : c == '?' ? OccupancyGrid::kUnknown : 0;
    }
  return g;
}

inline OccupancyGrid randomGrid(int w, int h, double density, unsigned seed) {
  OccupancyGrid g(geometry(w, h), 0);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  for (auto& c : g.cells) c = u(rng) < density ? OccupancyGrid::kOccupied : 0;
  return g;
}

}  // namespace slamnav::planning::fixtures
