// Exact traversal of every grid cell a segment crosses (Amanatides & Woo 1987,
// "A fast voxel traversal algorithm"), with the length of the segment in each.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>

#include "slamnav/planning/GridGeometry.h"

namespace slamnav::planning {

/// Calls visit(cell, length_m) for each cell the map-frame segment a-b crosses,
/// in order (cells may be out of bounds). Through an exact corner both side
/// cells are visited too, with length 0, since the segment touches them.
/// visit returns false to stop; the function returns false when stopped.
template <class Visit>
bool traverseSegment(const GridGeometry& g, const Eigen::Vector2d& a, const Eigen::Vector2d& b, Visit&& visit) {
  const Eigen::Vector2d pa((a.x() - g.origin_x_m) / g.resolution_m, (a.y() - g.origin_y_m) / g.resolution_m);
  const Eigen::Vector2d pb((b.x() - g.origin_x_m) / g.resolution_m, (b.y() - g.origin_y_m) / g.resolution_m);
  const Eigen::Vector2d d = pb - pa;
  const double len_m = d.norm() * g.resolution_m;
  Eigen::Vector2i c(static_cast<int>(std::floor(pa.x())), static_cast<int>(std::floor(pa.y())));
  const Eigen::Vector2i last(static_cast<int>(std::floor(pb.x())), static_cast<int>(std::floor(pb.y())));
  const int sx = d.x() > 0 ? 1 : -1, sy = d.y() > 0 ? 1 : -1;
  const double inf = std::numeric_limits<double>::infinity();
  const double dtx = d.x() != 0 ? 1.0 / std::abs(d.x()) : inf, dty = d.y() != 0 ? 1.0 / std::abs(d.y()) : inf;
  double tx = d.x() != 0 ? (sx > 0 ? (c.x() + 1 - pa.x()) : (pa.x() - c.x())) * dtx : inf;
  double ty = d.y() != 0 ? (sy > 0 ? (c.y() + 1 - pa.y()) : (pa.y() - c.y())) * dty : inf;
  double t = 0;
  while (true) {
    const double t_next = std::min({tx, ty, 1.0});
    if (!visit(c, (t_next - t) * len_m)) return false;
    if (c == last || t_next >= 1.0) return true;
    t = t_next;
    if (tx < ty - 1e-9) {
      c.x() += sx, tx += dtx;
    } else if (ty < tx - 1e-9) {
      c.y() += sy, ty += dty;
    } else {  // exactly through a corner
      if (!visit(Eigen::Vector2i(c.x() + sx, c.y()), 0.0) || !visit(Eigen::Vector2i(c.x(), c.y() + sy), 0.0))
        return false;
      c.x() += sx, c.y() += sy, tx += dtx, ty += dty;
    }
  }
}

}  // namespace slamnav::planning
