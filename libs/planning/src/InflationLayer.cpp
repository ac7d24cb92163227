// Static layer + inflation: obstacles from the grid, costs from their distance.
#include "slamnav/planning/InflationLayer.h"

#include <algorithm>
#include <cmath>

#include "slamnav/planning/DistanceTransform.h"

namespace slamnav::planning {

std::uint8_t inflationCost(double d_m, double inscribed_m, const InflationParams& p) {
  if (d_m <= 0) return cost::kLethal;
  if (d_m <= inscribed_m + 1e-6) return cost::kInscribed;  // DT distances are float
  if (d_m > std::max(p.inflation_radius_m, inscribed_m)) return cost::kFree;
  const double c = cost::kMaxNonObstacle * std::exp(-p.cost_scaling_per_m * (d_m - inscribed_m));
  return static_cast<std::uint8_t>(std::clamp(std::lround(c), 0L, long(cost::kMaxNonObstacle)));
}

Costmap buildStaticCostmap(const OccupancyGrid& grid, const Footprint& footprint, const InflationParams& p) {
  const GridGeometry& g = grid.geometry;
  std::vector<std::uint8_t> obstacle(g.cellCount(), 0);
  for (std::size_t i = 0; i < obstacle.size(); ++i) {
    const int occ = grid.cells[i];
    obstacle[i] = (occ >= p.lethal_threshold || (occ < 0 && p.unknown_is_lethal)) ? 1 : 0;
  }
  const std::vector<float> dist = distanceToMarked(obstacle, g.width, g.height);

  const double inscribed = footprint.inscribedRadius();
  Costmap out(g, cost::kFree);
  out.inscribed_radius_m = inscribed;
  out.circumscribed_radius_m = footprint.circumscribedRadius();
  out.inflation_radius_m = p.inflation_radius_m, out.cost_scaling_per_m = p.cost_scaling_per_m;
  // Distances are between cell centres: allow one cell diagonal of slack.
  const double slack_m = std::sqrt(2.0) * g.resolution_m;
  out.circumscribed_cost = std::min<std::uint8_t>(
      inflationCost(footprint.circumscribedRadius() + slack_m, inscribed, p), cost::kInscribed);
  for (std::size_t i = 0; i < obstacle.size(); ++i) {
    if (grid.cells[i] < 0 && !p.unknown_is_lethal) {
      out.cells[i] = cost::kUnknown;
      continue;
    }
    out.cells[i] = obstacle[i] ? cost::kLethal : inflationCost(dist[i] * g.resolution_m, inscribed, p);
  }
  return out;
}

}  // namespace slamnav::planning
