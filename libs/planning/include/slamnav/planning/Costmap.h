// A 2D costmap in the costmap_2d convention: 0 free, 1..252 graded inflation,
// 253 inscribed (the robot centre here means contact), 254 lethal, 255 unknown.
#pragma once

#include <cstdint>
#include <vector>

#include "slamnav/planning/GridGeometry.h"

namespace slamnav::planning {

namespace cost {
constexpr std::uint8_t kFree = 0;
constexpr std::uint8_t kMaxNonObstacle = 252;
constexpr std::uint8_t kInscribed = 253;
constexpr std::uint8_t kLethal = 254;
constexpr std::uint8_t kUnknown = 255;
}  // namespace cost

struct Costmap {
  GridGeometry geometry;
  std::vector<std::uint8_t> cells;  ///< row-major like OccupancyGrid
  double inscribed_radius_m = 0;      ///< of the footprint the costmap was inflated for
  double circumscribed_radius_m = 0;  ///< of the same footprint
  double inflation_radius_m = 0;      ///< inflation it was built with (0 = unknown)
  double cost_scaling_per_m = 0;      ///< (0 = unknown)
  /// Cost at the circumscribed radius plus one cell diagonal: a centre cheaper
  /// than this cannot put any part of a polygon footprint on a lethal cell
  /// (Nav2's trick). 0 when the inflation does not reach that far.
  std::uint8_t circumscribed_cost = cost::kInscribed;

  Costmap() = default;
  Costmap(const GridGeometry& g, std::uint8_t fill) : geometry(g), cells(g.cellCount(), fill) {}

  std::uint8_t at(int cx, int cy) const { return cells[geometry.index(cx, cy)]; }
  std::uint8_t& at(int cx, int cy) { return cells[geometry.index(cx, cy)]; }
  /// Cost under a map-frame point; kLethal outside the map.
  std::uint8_t costAt(const Eigen::Vector2d& p_map) const {
    const Eigen::Vector2i c = geometry.worldToCell(p_map);
    return geometry.inBounds(c) ? cells[geometry.index(c)] : cost::kLethal;
  }
};

}  // namespace slamnav::planning
