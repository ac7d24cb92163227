// Cost-bounded string pulling, then uniform resampling.
#include "slamnav/planning/PathSmoother.h"

#include <algorithm>
#include <cmath>

#include "slamnav/planning/SegmentTraversal.h"
#include "slamnav/planning/TraversalCost.h"

namespace slamnav::planning {

double segmentCost(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Costmap& costmap, double cost_weight,
                   bool allow_unknown) {
  // Each crossed cell's factor weighted by the length inside it (in cells, as A*).
  const TraversalCost tc(cost_weight, allow_unknown);
  const GridGeometry& g = costmap.geometry;
  double total = 0;
  const bool passable = traverseSegment(g, a, b, [&](const Eigen::Vector2i& c, double len_m) {
    if (!g.inBounds(c)) return false;
    const double f = tc.factor[costmap.cells[g.index(c)]];
    total += f * len_m / g.resolution_m;
    return f >= 0;
  });
  return passable ? total : -1.0;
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
