#include "slamnav/sim/Shape2.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace slamnav::sim {
namespace {

double pointSegmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double s = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + s * ab - p).norm();
}

bool insidePolygon(const std::vector<Eigen::Vector2d>& v, const Eigen::Vector2d& p) {
  bool inside = false;
  for (size_t i = 0, j = v.size() - 1; i < v.size(); j = i++) {
    if ((v[i].y() > p.y()) != (v[j].y() > p.y()) &&
        p.x() < (v[j].x() - v[i].x()) * (p.y() - v[i].y()) / (v[j].y() - v[i].y()) + v[i].x())
      inside = !inside;
  }
  return inside;
}

// Ray o + t d against segment a-b; returns t >= 0 of the crossing.
std::optional<double> raySegment(const Eigen::Vector2d& o, const Eigen::Vector2d& d, const Eigen::Vector2d& a,
                                 const Eigen::Vector2d& b) {
  const Eigen::Vector2d e = b - a;
  const double den = d.x() * e.y() - d.y() * e.x();
  if (std::abs(den) < 1e-12) return std::nullopt;
  const Eigen::Vector2d w = a - o;
  const double t = (w.x() * e.y() - w.y() * e.x()) / den;
  const double s = (w.x() * d.y() - w.y() * d.x()) / den;
  if (t < 0 || s < 0 || s > 1) return std::nullopt;
  return t;
}

}  // namespace

Shape2 Shape2::circle(const Eigen::Vector2d& center, double radius_m) {
  assert(radius_m >= 0);
  Shape2 s;
  s.is_circle_ = true;
  s.center_ = center;
  s.radius_ = radius_m;
  return s;
}

Shape2 Shape2::polygon(std::vector<Eigen::Vector2d> vertices) {
  assert(vertices.size() >= 3);
  Shape2 s;
  s.is_circle_ = false;
  s.center_ = Eigen::Vector2d::Zero();
  for (const auto& v : vertices) s.center_ += v;
  s.center_ /= static_cast<double>(vertices.size());
  s.vertices_ = std::move(vertices);
  return s;
}

Shape2 Shape2::rectangle(double x0, double y0, double x1, double y1) {
  return polygon({{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}});
}

double Shape2::signedDistance(const Eigen::Vector2d& p) const {
  if (is_circle_) return (p - center_).norm() - radius_;
  double d = std::numeric_limits<double>::infinity();
  for (size_t i = 0, j = vertices_.size() - 1; i < vertices_.size(); j = i++)
    d = std::min(d, pointSegmentDistance(p, vertices_[j], vertices_[i]));
  return insidePolygon(vertices_, p) ? -d : d;
}

double Shape2::distanceTo(const Shape2& other) const {
  if (other.is_circle_) return signedDistance(other.center_) - other.radius_;
  if (is_circle_) return other.signedDistance(center_) - radius_;
  double d = std::numeric_limits<double>::infinity();
  for (const auto& v : other.vertices_) d = std::min(d, signedDistance(v));
  for (const auto& v : vertices_) d = std::min(d, other.signedDistance(v));
  return d;
}

std::optional<double> Shape2::rayHit(const Eigen::Vector2d& origin, const Eigen::Vector2d& dir) const {
  if (is_circle_) {
    // |o + t d - c|^2 = r^2 with |d| = 1.
    const Eigen::Vector2d oc = origin - center_;
    const double b = oc.dot(dir), c = oc.squaredNorm() - radius_ * radius_;
    const double disc = b * b - c;
    if (disc < 0) return std::nullopt;
    const double sq = std::sqrt(disc);
    if (-b - sq >= 0) return -b - sq;
    if (-b + sq >= 0) return 0.0;  // origin inside: hit immediately
    return std::nullopt;
  }
  if (insidePolygon(vertices_, origin)) return 0.0;
  std::optional<double> best;
  for (size_t i = 0, j = vertices_.size() - 1; i < vertices_.size(); j = i++) {
    const auto t = raySegment(origin, dir, vertices_[j], vertices_[i]);
    if (t && (!best || *t < *best)) best = t;
  }
  return best;
}

double Shape2::boundingRadius() const {
  if (is_circle_) return radius_;
  double r = 0;
  for (const auto& v : vertices_) r = std::max(r, (v - center_).norm());
  return r;
}

Shape2 Shape2::transformed(double x, double y, double yaw) const {
  const double c = std::cos(yaw), s = std::sin(yaw);
  const auto apply = [&](const Eigen::Vector2d& p) {
    return Eigen::Vector2d(x + c * p.x() - s * p.y(), y + s * p.x() + c * p.y());
  };
  if (is_circle_) return circle(apply(center_), radius_);
  std::vector<Eigen::Vector2d> v;
  v.reserve(vertices_.size());
  for (const auto& p : vertices_) v.push_back(apply(p));
  return polygon(std::move(v));
}

}  // namespace slamnav::sim
