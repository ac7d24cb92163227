// Footprint geometry: inscribed/circumscribed radii and point containment.
#include "slamnav/planning/Footprint.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace slamnav::planning {

double distanceToSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

namespace {
bool insidePolygon(const std::vector<Eigen::Vector2d>& v, const Eigen::Vector2d& p) {
  bool inside = false;  // even-odd rule
  for (std::size_t i = 0, j = v.size() - 1; i < v.size(); j = i++) {
    if ((v[i].y() > p.y()) != (v[j].y() > p.y()) &&
        p.x() < (v[j].x() - v[i].x()) * (p.y() - v[i].y()) / (v[j].y() - v[i].y()) + v[i].x())
      inside = !inside;
  }
  return inside;
}
}  // namespace

void FootprintParams::validate() const {
  if (shape == "polygon") {
    if (polygon_xy_m.size() < 6 || polygon_xy_m.size() % 2 != 0)
      throw config::InvalidParam("polygon_xy_m", "needs at least 3 vertices as x y pairs");
    try {
      Footprint::fromParams(*this);
    } catch (const std::invalid_argument& e) {
      throw config::InvalidParam("polygon_xy_m", e.what());
    }
  }
}

Footprint Footprint::circle(double radius_m) {
  Footprint f;
  f.inscribed_m_ = f.circumscribed_m_ = radius_m;
  return f;
}

Footprint Footprint::polygon(std::vector<Eigen::Vector2d> vertices_base) {
  if (vertices_base.size() < 3) throw std::invalid_argument("a polygon footprint needs 3 or more vertices");
  if (!insidePolygon(vertices_base, Eigen::Vector2d::Zero()))
    throw std::invalid_argument("the polygon footprint must contain the base origin");
  Footprint f;
  f.vertices_ = std::move(vertices_base);
  f.inscribed_m_ = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < f.vertices_.size(); ++i) {
    const auto& a = f.vertices_[i];
    const auto& b = f.vertices_[(i + 1) % f.vertices_.size()];
    f.inscribed_m_ = std::min(f.inscribed_m_, distanceToSegment(Eigen::Vector2d::Zero(), a, b));
    f.circumscribed_m_ = std::max(f.circumscribed_m_, a.norm());
  }
  return f;
}

Footprint Footprint::fromParams(const FootprintParams& p) {
  if (p.shape == "circle") return circle(p.radius_m);
  std::vector<Eigen::Vector2d> v;
  for (std::size_t i = 0; i + 1 < p.polygon_xy_m.size(); i += 2)
    v.emplace_back(p.polygon_xy_m[i], p.polygon_xy_m[i + 1]);
  return polygon(std::move(v));
}

bool Footprint::contains(const Eigen::Vector2d& p_base, double margin_m) const {
  if (isCircle()) return p_base.squaredNorm() <= (inscribed_m_ + margin_m) * (inscribed_m_ + margin_m);
  if (p_base.norm() > circumscribed_m_ + margin_m) return false;
  if (insidePolygon(vertices_, p_base)) return true;
  if (margin_m <= 0) return false;
  for (std::size_t i = 0; i < vertices_.size(); ++i)
    if (distanceToSegment(p_base, vertices_[i], vertices_[(i + 1) % vertices_.size()]) <= margin_m) return true;
  return false;
}

}  // namespace slamnav::planning
