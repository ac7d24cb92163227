// Tiny in-memory worlds for the simulator tests.
#pragma once

#include <mrpt/maps/COccupancyGridMap2D.h>

#include <memory>

#include "slamnav/sim/WorldMap.h"

namespace slamnav::sim::test {

/// A free square [0, size]^2 at `res`, with optional occupied box [x0,x1] x [y0,y1].
inline WorldMap boxWorld(double size, double res, double x0 = 0, double y0 = 0, double x1 = 0, double y1 = 0) {
  auto g = std::make_shared<mrpt::maps::COccupancyGridMap2D>(0.0f, static_cast<float>(size), 0.0f,
                                                             static_cast<float>(size), static_cast<float>(res));
  g->fill(1.0f);
  for (unsigned cy = 0; cy < g->getSizeY(); ++cy)
    for (unsigned cx = 0; cx < g->getSizeX(); ++cx) {
      const double x = g->idx2x(cx), y = g->idx2y(cy);
      if (x >= x0 && x <= x1 && y >= y0 && y <= y1) g->setCell(cx, cy, 0.0f);
    }
  return WorldMap(g);
}

}  // namespace slamnav::sim::test
