// Static costmap from an occupancy grid: lethal cells, the inscribed radius of
// the footprint and a graded inflation decaying with the obstacle distance.
#pragma once

#include <cstdint>

#include "slamnav/config/Field.h"
#include "slamnav/planning/Costmap.h"
#include "slamnav/planning/Footprint.h"
#include "slamnav/planning/OccupancyGrid.h"

namespace slamnav::planning {

struct InflationParams {
  int lethal_threshold = 65;       ///< occupancy percent at or above which a cell is an obstacle
  bool unknown_is_lethal = false;  ///< otherwise unknown cells keep cost 255 (the planner decides)
  double inflation_radius_m = 1.0;  ///< beyond this distance the cost is 0
  double cost_scaling_per_m = 3.0;  ///< cost = 252 * exp(-scaling * (d - inscribed))

  template <class V>
  void visit(V& v) {
    v.field("lethal_threshold", lethal_threshold, "occupancy percent treated as an obstacle", config::between(1, 100));
    v.field("unknown_is_lethal", unknown_is_lethal, "treat unknown cells as obstacles");
    v.field("inflation_radius_m", inflation_radius_m, "distance where inflation cost reaches 0", config::nonNegative());
    v.field("cost_scaling_per_m", cost_scaling_per_m, "exponential decay rate of the inflation", config::positive());
  }
  void validate() const {}
};

/// Inflation cost of a cell at distance d_m from the nearest obstacle (Nav2 formula).
std::uint8_t inflationCost(double d_m, double inscribed_m, const InflationParams& p);

/// Build the static costmap (distance transform over the whole grid).
Costmap buildStaticCostmap(const OccupancyGrid& grid, const Footprint& footprint, const InflationParams& p);

}  // namespace slamnav::planning
