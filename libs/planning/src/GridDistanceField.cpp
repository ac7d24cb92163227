#include "slamnav/planning/GridDistanceField.h"

#include <algorithm>
#include <cmath>
#include <queue>

namespace slamnav::planning {

GridDistanceField distanceFromGoal(const Costmap& costmap, const Eigen::Vector2d& goal, bool allow_unknown,
                                   const Eigen::Vector2d& box_min, const Eigen::Vector2d& box_max) {
  const GridGeometry& g = costmap.geometry;
  GridDistanceField f;
  f.geometry = g;
  f.distance_m.assign(g.cellCount(), std::numeric_limits<float>::infinity());
  const Eigen::Vector2i lo = g.worldToCell(box_min).cwiseMax(Eigen::Vector2i(0, 0));
  const Eigen::Vector2i hi = g.worldToCell(box_max).cwiseMin(Eigen::Vector2i(g.width - 1, g.height - 1));
  const Eigen::Vector2i start = g.worldToCell(goal);
  if (!g.inBounds(start)) return f;
  const auto passable = [&](int x, int y) {
    const std::uint8_t c = costmap.at(x, y);
    return c < cost::kInscribed || (allow_unknown && c == cost::kUnknown);
  };
  using Item = std::pair<float, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  f.distance_m[g.index(start)] = 0;  // the goal cell itself, even inside the inflation
  open.push({0.f, g.index(start)});
  const float r = float(g.resolution_m), rd = float(g.resolution_m * std::sqrt(2.0));
  while (!open.empty()) {
    const auto [d, i] = open.top();
    open.pop();
    if (d > f.distance_m[i]) continue;
    const int x = int(i % std::size_t(g.width)), y = int(i / std::size_t(g.width));
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        if (!dx && !dy) continue;
        const int nx = x + dx, ny = y + dy;
        if (nx < lo.x() || ny < lo.y() || nx > hi.x() || ny > hi.y() || !passable(nx, ny)) continue;
        const float nd = d + (dx && dy ? rd : r);
        float& slot = f.distance_m[g.index(nx, ny)];
        if (nd < slot) slot = nd, open.push({nd, g.index(nx, ny)});
      }
  }
  return f;
}

}  // namespace slamnav::planning
