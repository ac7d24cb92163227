// The graph A* searches: 8-connected cells, edge cost = length * (1 + w * c/252)
// with c the cost of the entered cell. Because every factor is >= 1, the
// octile distance is an admissible and consistent heuristic.
#pragma once

#include <array>
#include <cstdint>

#include "slamnav/planning/Costmap.h"

namespace slamnav::planning {

/// Per-cost multipliers of the edge length; negative = impassable. Stored as
/// float (the planner packs them into its 16-byte cells); this table *is* the
/// graph's weights, so every user (planner, smoother, tests) agrees exactly.
struct TraversalCost {
  std::array<float, 256> factor{};

  /// cost_weight 0 gives the geometric shortest path; unknown cells cost like
  /// free ones when allowed, else they block.
  TraversalCost(double cost_weight, bool allow_unknown) {
    for (int c = 0; c < 256; ++c)
      factor[c] = static_cast<float>(c <= cost::kMaxNonObstacle ? 1.0 + cost_weight * c / double(cost::kMaxNonObstacle)
                                                                  : -1.0);
    if (allow_unknown) factor[cost::kUnknown] = 1.0f;
  }
  bool passable(std::uint8_t c) const { return factor[c] >= 0; }
};

/// 8-neighbourhood in a fixed order: 4 axis moves then 4 diagonals.
constexpr std::array<int, 8> kNeighbourDx = {1, -1, 0, 0, 1, -1, 1, -1};
constexpr std::array<int, 8> kNeighbourDy = {0, 0, 1, -1, 1, 1, -1, -1};
constexpr double kSqrt2 = 1.4142135623730951;

/// Octile distance in cells.
inline double octileDistance(int dx, int dy) {
  dx = dx < 0 ? -dx : dx;
  dy = dy < 0 ? -dy : dy;
  return dx > dy ? (dx - dy) + kSqrt2 * dy : (dy - dx) + kSqrt2 * dx;
}

}  // namespace slamnav::planning
