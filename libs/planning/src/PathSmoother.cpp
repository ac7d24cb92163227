// Cost-bounded string pulling, then uniform resampling.
#include "slamnav/planning/PathSmoother.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "slamnav/planning/TraversalCost.h"

namespace slamnav::planning {

double segmentCost(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Costmap& costmap, double cost_weight,
                   bool allow_unknown) {
  // Exact traversal of every cell the segment crosses (Amanatides & Woo 1987),
  // weighting each cell's factor by the length inside it.
  const TraversalCost tc(cost_weight, allow_unknown);
  const GridGeometry& g = costmap.geometry;
  const Eigen::Vector2d pa((a.x() - g.origin_x_m) / g.resolution_m, (a.y() - g.origin_y_m) / g.resolution_m);
  const Eigen::Vector2d pb((b.x() - g.origin_x_m) / g.resolution_m, (b.y() - g.origin_y_m) / g.resolution_m);
  const Eigen::Vector2d d = pb - pa;
  const double len = d.norm();
  Eigen::Vector2i c(static_cast<int>(std::floor(pa.x())), static_cast<int>(std::floor(pa.y())));
  const Eigen::Vector2i last(static_cast<int>(std::floor(pb.x())), static_cast<int>(std::floor(pb.y())));
  const int sx = d.x() > 0 ? 1 : -1, sy = d.y() > 0 ? 1 : -1;
  const double inf = std::numeric_limits<double>::infinity();
  const double dtx = d.x() != 0 ? 1.0 / std::abs(d.x()) : inf, dty = d.y() != 0 ? 1.0 / std::abs(d.y()) : inf;
  double tx = d.x() != 0 ? (sx > 0 ? (c.x() + 1 - pa.x()) : (pa.x() - c.x())) * dtx : inf;
  double ty = d.y() != 0 ? (sy > 0 ? (c.y() + 1 - pa.y()) : (pa.y() - c.y())) * dty : inf;
  double t = 0, total = 0;
  while (true) {
    if (!g.inBounds(c)) return -1;
    const double f = tc.factor[costmap.cells[g.index(c)]];
    if (f < 0) return -1;
    const double t_next = std::min({tx, ty, 1.0});
    total += f * (t_next - t) * len;
    if (c == last || t_next >= 1.0) break;
    t = t_next;
    if (tx < ty - 1e-9) c.x() += sx, tx += dtx;
    else if (ty < tx - 1e-9) c.y() += sy, ty += dty;
    else {  // exactly through a corner: it touches both side cells, so they must be passable too
      for (const Eigen::Vector2i& side : {Eigen::Vector2i(c.x() + sx, c.y()), Eigen::Vector2i(c.x(), c.y() + sy)})
        if (!g.inBounds(side) || tc.factor[costmap.cells[g.index(side)]] < 0) return -1;
      c.x() += sx, c.y() += sy, tx += dtx, ty += dty;
    }
  }
  return total;
}

namespace {
std::vector<Eigen::Vector2d> resample(const std::vector<Eigen::Vector2d>& v, double spacing) {
  if (spacing <= 0 || v.size() < 2) return v;
  std::vector<Eigen::Vector2d> out{v.front()};
  for (std::size_t i = 1; i < v.size(); ++i) {
    const double len = (v[i] - v[i - 1]).norm();
    const int n = std::max(1, static_cast<int>(std::ceil(len / spacing)));
    for (int k = 1; k <= n; ++k) out.push_back(v[i - 1] + (v[i] - v[i - 1]) * (double(k) / n));
  }
  return out;
}
}  // namespace

SmoothedPath smoothPath(const std::vector<Eigen::Vector2d>& path, const Costmap& costmap, const PathSmootherParams& p) {
  SmoothedPath out;
  if (path.size() < 3) {
    out.points = path;
  } else {
    // Cumulative A*-model cost along the input, so any run's cost is a difference.
    std::vector<double> cum(path.size(), 0.0);
    for (std::size_t i = 1; i < path.size(); ++i) {
      const double c = segmentCost(path[i - 1], path[i], costmap, p.cost_weight, p.allow_unknown);
      cum[i] = cum[i - 1] + std::max(c, 0.0);
    }
    std::vector<Eigen::Vector2d> vertices{path.front()};
    std::size_t anchor = 0;
    while (anchor + 1 < path.size()) {
      std::size_t best = anchor + 1;
      double run_m = 0;
      for (std::size_t j = anchor + 2; j < path.size(); ++j) {
        run_m += (path[j] - path[j - 1]).norm();
        if (run_m > p.max_shortcut_m) break;
        const double c = segmentCost(path[anchor], path[j], costmap, p.cost_weight, p.allow_unknown);
        if (c < 0) break;  // the segment would touch the inscribed zone
        if (c <= cum[j] - cum[anchor] + 1e-9) best = j;
      }
      vertices.push_back(path[best]);
      anchor = best;
    }
    out.vertices = vertices.size();
    out.points = resample(vertices, p.output_spacing_m);
  }
  for (std::size_t i = 1; i < out.points.size(); ++i) out.length_m += (out.points[i] - out.points[i - 1]).norm();
  return out;
}

}  // namespace slamnav::planning
