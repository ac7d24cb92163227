#include "slamnav/planning/CostmapWindow.h"

#include <cmath>
#include <stdexcept>

namespace slamnav::planning {

Costmap extractWindow(const Costmap& map, const Eigen::Vector2d& centre_map, double size_m) {
  const GridGeometry& g = map.geometry;
  const int n = std::max(1, static_cast<int>(std::lround(size_m / g.resolution_m)));
  const Eigen::Vector2i c = g.worldToCell(centre_map);
  const Eigen::Vector2i lo = c - Eigen::Vector2i(n / 2, n / 2);
  GridGeometry w = g;
  w.width = w.height = n;
  w.origin_x_m = g.origin_x_m + lo.x() * g.resolution_m;
  w.origin_y_m = g.origin_y_m + lo.y() * g.resolution_m;
  Costmap out(w, cost::kLethal);
  out.inscribed_radius_m = map.inscribed_radius_m;
  out.circumscribed_radius_m = map.circumscribed_radius_m;
  out.circumscribed_cost = map.circumscribed_cost;
  out.inflation_radius_m = map.inflation_radius_m, out.cost_scaling_per_m = map.cost_scaling_per_m;
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x)
      if (g.inBounds(lo.x() + x, lo.y() + y)) out.at(x, y) = map.at(lo.x() + x, lo.y() + y);
  return out;
}

Eigen::Vector2i windowOffset(const GridGeometry& map, const GridGeometry& window) {
  if (std::abs(map.resolution_m - window.resolution_m) > 1e-12)
    throw std::invalid_argument("window and map resolutions differ");
  const double ox = (window.origin_x_m - map.origin_x_m) / map.resolution_m;
  const double oy = (window.origin_y_m - map.origin_y_m) / map.resolution_m;
  const Eigen::Vector2i off(static_cast<int>(std::lround(ox)), static_cast<int>(std::lround(oy)));
  if (std::abs(ox - off.x()) > 1e-6 || std::abs(oy - off.y()) > 1e-6)
    throw std::invalid_argument("window is not aligned with the map grid");
  return off;
}

}  // namespace slamnav::planning
