// Planar shapes of the simulator (robot footprint, pedestrians, doors): a
// circle or a simple polygon, with signed distance and ray casting.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

namespace slamnav::sim {

class Shape2 {
 public:
  static Shape2 circle(const Eigen::Vector2d& center, double radius_m);
  /// A simple polygon (either winding); needs at least 3 vertices.
  static Shape2 polygon(std::vector<Eigen::Vector2d> vertices);
  /// Axis-aligned rectangle [x0,x1] x [y0,y1].
  static Shape2 rectangle(double x0, double y0, double x1, double y1);

  bool isCircle() const { return is_circle_; }
  const Eigen::Vector2d& center() const { return center_; }
  double radius() const { return radius_; }
  const std::vector<Eigen::Vector2d>& vertices() const { return vertices_; }

  /// Signed distance from `p` to the boundary: negative inside.
  double signedDistance(const Eigen::Vector2d& p) const;
  /// Lower bound of the distance between the two shapes (exact for a circle
  /// against anything; for two polygons, exact when they do not overlap).
  double distanceTo(const Shape2& other) const;
  /// Distance along the unit direction `dir` from `origin` to the first boundary hit.
  std::optional<double> rayHit(const Eigen::Vector2d& origin, const Eigen::Vector2d& dir) const;
  /// Radius of the smallest circle centred on center() that holds the shape.
  double boundingRadius() const;
  /// The shape moved by the rigid transform (x, y, yaw).
  Shape2 transformed(double x, double y, double yaw) const;

 private:
  bool is_circle_ = true;
  Eigen::Vector2d center_ = Eigen::Vector2d::Zero();
  double radius_ = 0;
  std::vector<Eigen::Vector2d> vertices_;
};

}  // namespace slamnav::sim
