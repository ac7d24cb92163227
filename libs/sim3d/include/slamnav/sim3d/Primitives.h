// The shapes a 3D world is built from and their exact ray intersections:
// yaw-rotated boxes (buildings, parked cars, walls), vertical capped cylinders
// (poles, tree trunks) and planes (ground). Pure functions over Eigen values.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>

namespace slamnav::sim3d {

/// A ray origin + t * dir (dir unit length), t in [0, t_max].
struct Ray {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  Eigen::Vector3d dir = Eigen::Vector3d::UnitX();
};

/// Box with vertical sides, rotated by yaw about its vertical axis.
struct Box {
  Eigen::Vector2d center_m = Eigen::Vector2d::Zero();
  Eigen::Vector2d half_size_m = Eigen::Vector2d::Ones();  ///< along its own x and y
  double z_min_m = 0, z_max_m = 1;
  double yaw_rad = 0;
  std::uint8_t reflectivity = 80;
};

/// Vertical cylinder with flat caps.
struct Cylinder {
  Eigen::Vector2d center_m = Eigen::Vector2d::Zero();
  double radius_m = 0.1;
  double z_min_m = 0, z_max_m = 1;
  std::uint8_t reflectivity = 40;
};

/// The plane normal . x = offset_m (normal unit length); hit from either side.
struct Plane {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double offset_m = 0;
  std::uint8_t reflectivity = 20;
};

/// Smallest t in (t_min, t_max] where the ray meets the shape, if any.
std::optional<double> intersect(const Ray& ray, const Box& box, double t_max);
std::optional<double> intersect(const Ray& ray, const Cylinder& cyl, double t_max);
std::optional<double> intersect(const Ray& ray, const Plane& plane, double t_max);

/// Axis-aligned xy footprint of a shape: (min, max).
struct Footprint {
  Eigen::Vector2d min, max;
};
Footprint footprint(const Box& box);
Footprint footprint(const Cylinder& cyl);

}  // namespace slamnav::sim3d
