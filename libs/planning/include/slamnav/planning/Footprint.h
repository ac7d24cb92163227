// The robot outline in the base frame: a circle or a polygon. The costmap
// inflates for its inscribed radius; controllers check it exactly.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "slamnav/config/Field.h"

namespace slamnav::planning {

struct FootprintParams {
  std::string shape = "circle";
  double radius_m = 0.3;
  /// Polygon vertices in the base frame, "x1 y1 x2 y2 ...", counter-clockwise or not.
  std::vector<double> polygon_xy_m = {};

  template <class V>
  void visit(V& v) {
    v.field("shape", shape, "circle or polygon", config::Choices{{"circle", "polygon"}});
    v.field("radius_m", radius_m, "radius of a circular robot", config::positive());
    v.field("polygon_xy_m", polygon_xy_m, "polygon vertices x1 y1 x2 y2 ... in the base frame");
  }
  void validate() const;
};

class Footprint {
 public:
  static Footprint circle(double radius_m);
  /// Throws std::invalid_argument for fewer than 3 vertices or a polygon not containing the origin.
  static Footprint polygon(std::vector<Eigen::Vector2d> vertices_base);
  static Footprint fromParams(const FootprintParams& p);

  bool isCircle() const { return vertices_.empty(); }
  const std::vector<Eigen::Vector2d>& vertices() const { return vertices_; }
  /// Largest circle around the base origin inside the outline.
  double inscribedRadius() const { return inscribed_m_; }
  /// Smallest circle around the base origin containing the outline.
  double circumscribedRadius() const { return circumscribed_m_; }
  /// True when the base-frame point lies inside the outline grown by margin_m.
  bool contains(const Eigen::Vector2d& p_base, double margin_m = 0.0) const;

 private:
  std::vector<Eigen::Vector2d> vertices_;
  double inscribed_m_ = 0;
  double circumscribed_m_ = 0;
};

/// Distance from p to the segment [a, b].
double distanceToSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b);

}  // namespace slamnav::planning
