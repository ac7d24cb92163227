#include "slamnav/sim3d/Primitives.h"

#include <cmath>
#include <limits>

namespace slamnav::sim3d {

namespace {
constexpr double kEps = 1e-9;  // rays starting on a surface do not hit it again

// Slab test of one axis; narrows [t0, t1]; false when empty.
bool slab(double o, double d, double lo, double hi, double& t0, double& t1) {
  if (std::abs(d) < 1e-15) return o >= lo && o <= hi;
  double a = (lo - o) / d, b = (hi - o) / d;
  if (a > b) std::swap(a, b);
  t0 = std::max(t0, a);
  t1 = std::min(t1, b);
  return t0 <= t1;
}
}  // namespace

std::optional<double> intersect(const Ray& ray, const Box& box, double t_max) {
  // Into the box frame: translate, rotate by -yaw.
  const double c = std::cos(box.yaw_rad), s = std::sin(box.yaw_rad);
  const Eigen::Vector2d rel = ray.origin.head<2>() - box.center_m;
  const double ox = c * rel.x() + s * rel.y(), oy = -s * rel.x() + c * rel.y();
  const double dx = c * ray.dir.x() + s * ray.dir.y(), dy = -s * ray.dir.x() + c * ray.dir.y();
  double t0 = -std::numeric_limits<double>::infinity(), t1 = std::numeric_limits<double>::infinity();
  if (!slab(ox, dx, -box.half_size_m.x(), box.half_size_m.x(), t0, t1)) return std::nullopt;
  if (!slab(oy, dy, -box.half_size_m.y(), box.half_size_m.y(), t0, t1)) return std::nullopt;
  if (!slab(ray.origin.z(), ray.dir.z(), box.z_min_m, box.z_max_m, t0, t1)) return std::nullopt;
  // From outside the entry, from inside the exit (seen from within a shape).
  const double t = t0 > kEps ? t0 : t1;
  if (t <= kEps || t > t_max) return std::nullopt;
  return t;
}

std::optional<double> intersect(const Ray& ray, const Cylinder& cyl, double t_max) {
  const Eigen::Vector2d o = ray.origin.head<2>() - cyl.center_m;
  const Eigen::Vector2d d = ray.dir.head<2>();
  double best = std::numeric_limits<double>::infinity();
  // Side: |o + t d|^2 = r^2, z within the caps.
  const double a = d.squaredNorm();
  if (a > 1e-15) {
    const double b = o.dot(d), cc = o.squaredNorm() - cyl.radius_m * cyl.radius_m;
    const double disc = b * b - a * cc;
    if (disc >= 0) {
      const double sq = std::sqrt(disc);
      for (double t : {(-b - sq) / a, (-b + sq) / a}) {
        if (t <= kEps || t >= best) continue;
        const double z = ray.origin.z() + t * ray.dir.z();
        if (z >= cyl.z_min_m && z <= cyl.z_max_m) best = t;
      }
    }
  }
  // Caps.
  if (std::abs(ray.dir.z()) > 1e-15) {
    for (double zc : {cyl.z_min_m, cyl.z_max_m}) {
      const double t = (zc - ray.origin.z()) / ray.dir.z();
      if (t <= kEps || t >= best) continue;
      if ((o + t * d).squaredNorm() <= cyl.radius_m * cyl.radius_m) best = t;
    }
  }
  if (best > t_max) return std::nullopt;
  return best;
}

std::optional<double> intersect(const Ray& ray, const Plane& plane, double t_max) {
  const double den = plane.normal.dot(ray.dir);
  if (std::abs(den) < 1e-15) return std::nullopt;
  const double t = (plane.offset_m - plane.normal.dot(ray.origin)) / den;
  if (t <= kEps || t > t_max) return std::nullopt;
  return t;
}

Footprint footprint(const Box& box) {
  const double c = std::abs(std::cos(box.yaw_rad)), s = std::abs(std::sin(box.yaw_rad));
  const Eigen::Vector2d ext(c * box.half_size_m.x() + s * box.half_size_m.y(),
                            s * box.half_size_m.x() + c * box.half_size_m.y());
  return {box.center_m - ext, box.center_m + ext};
}

Footprint footprint(const Cylinder& cyl) {
  const Eigen::Vector2d r(cyl.radius_m, cyl.radius_m);
  return {cyl.center_m - r, cyl.center_m + r};
}

}  // namespace slamnav::sim3d
