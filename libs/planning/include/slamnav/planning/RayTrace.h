// Integer line traversal (Bresenham) between two cells, for scan clearing.
#pragma once

#include <Eigen/Core>
#include <cstdlib>

namespace slamnav::planning {

/// Calls visit(cx, cy) for each cell on the 8-connected line from a to b,
/// a included, b excluded when include_end is false. visit returns false to stop.
template <class Visit>
void traceLine(const Eigen::Vector2i& a, const Eigen::Vector2i& b, bool include_end, Visit&& visit) {
  int x = a.x(), y = a.y();
  const int dx = std::abs(b.x() - x), dy = -std::abs(b.y() - y);
  const int sx = x < b.x() ? 1 : -1, sy = y < b.y() ? 1 : -1;
  int err = dx + dy;
  while (true) {
    const bool at_end = (x == b.x() && y == b.y());
    if (at_end && !include_end) return;
    if (!visit(x, y) || at_end) return;
    const int e2 = 2 * err;
    if (e2 >= dy) { err += dy; x += sx; }
    if (e2 <= dx) { err += dx; y += sy; }
  }
}

}  // namespace slamnav::planning
