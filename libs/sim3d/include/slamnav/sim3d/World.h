// A static 3D world of boxes, cylinders and planes with a uniform xy grid for
// ray casting: a ray visits the grid cells it crosses (Amanatides & Woo 1987)
// and stops at the first cell whose far side lies beyond its nearest hit, so a
// VLP-16 sweep (~29 000 rays) costs milliseconds in a world of thousands of shapes.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "slamnav/sim3d/Primitives.h"

namespace slamnav::sim3d {

struct RayHit {
  double range_m = 0;
  std::uint8_t reflectivity = 0;
};

class World {
 public:
  /// `cell_size_m`: side of the grid cells holding the boxes and cylinders.
  World(std::vector<Box> boxes, std::vector<Cylinder> cylinders, std::vector<Plane> planes,
        double cell_size_m = 4.0);

  /// Nearest hit along the ray within max_range_m.
  std::optional<RayHit> castRay(const Ray& ray, double max_range_m) const;

  const std::vector<Box>& boxes() const { return boxes_; }
  const std::vector<Cylinder>& cylinders() const { return cylinders_; }
  const std::vector<Plane>& planes() const { return planes_; }

 private:
  // A shape index: boxes first, then cylinders.
  void testCell(int cx, int cy, const Ray& ray, double& best_t, std::uint8_t& refl) const;

  std::vector<Box> boxes_;
  std::vector<Cylinder> cylinders_;
  std::vector<Plane> planes_;
  double cell_m_;
  Eigen::Vector2d origin_m_ = Eigen::Vector2d::Zero();  ///< grid corner
  int nx_ = 0, ny_ = 0;
  std::vector<std::uint32_t> cell_start_;  ///< CSR layout: cell -> [start, start+1) into items_
  std::vector<std::uint32_t> items_;
};

}  // namespace slamnav::sim3d
