// Geometry shared by every planar grid of the planner: size, resolution and
// the map-frame position of the lower-left corner of cell (0, 0).
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstddef>

namespace slamnav::planning {

struct GridGeometry {
  int width = 0;    ///< cells along x
  int height = 0;   ///< cells along y
  double resolution_m = 0.05;
  double origin_x_m = 0;  ///< map-frame x of the corner of cell (0,0)
  double origin_y_m = 0;

  std::size_t cellCount() const { return static_cast<std::size_t>(width) * height; }
  bool inBounds(int cx, int cy) const { return cx >= 0 && cy >= 0 && cx < width && cy < height; }
  bool inBounds(const Eigen::Vector2i& c) const { return inBounds(c.x(), c.y()); }
  std::size_t index(int cx, int cy) const { return static_cast<std::size_t>(cy) * width + cx; }
  std::size_t index(const Eigen::Vector2i& c) const { return index(c.x(), c.y()); }

  /// Cell containing the map-frame point p (may be out of bounds).
  Eigen::Vector2i worldToCell(const Eigen::Vector2d& p_map) const {
    return {static_cast<int>(std::floor((p_map.x() - origin_x_m) / resolution_m)),
            static_cast<int>(std::floor((p_map.y() - origin_y_m) / resolution_m))};
  }
  /// Map-frame centre of a cell.
  Eigen::Vector2d cellCenter(const Eigen::Vector2i& c) const {
    return {origin_x_m + (c.x() + 0.5) * resolution_m, origin_y_m + (c.y() + 0.5) * resolution_m};
  }
  bool sameAs(const GridGeometry& o) const {
    return width == o.width && height == o.height && resolution_m == o.resolution_m &&
           origin_x_m == o.origin_x_m && origin_y_m == o.origin_y_m;
  }
};

}  // namespace slamnav::planning
