// Synthetic structured scenes for the 3D registration tests: planes sampled on
// grids (floor, walls, boxes), optionally with noise, and a sensor that sees
// every scene point within its range.
#pragma once

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "slamnav/odometry3d/Cloud3.h"

namespace slamnav::odometry3d::test {

/// Points on the rectangle origin + s*u + t*v, s in [0, su], t in [0, sv], spacing `step`, grid shifted by `phase`.
inline void addPlane(std::vector<Eigen::Vector3f>& pts, const Eigen::Vector3f& origin, const Eigen::Vector3f& u,
                     const Eigen::Vector3f& v, float su, float sv, float step, float phase = 0.f) {
  for (float s = phase * step; s <= su; s += step)
    for (float t = phase * step; t <= sv; t += step) pts.push_back(origin + s * u + t * v);
}

/// An axis-aligned box's five visible faces (no bottom).
inline void addBox(std::vector<Eigen::Vector3f>& pts, const Eigen::Vector3f& lo, const Eigen::Vector3f& size, float step,
                   float phase = 0.f) {
  const Eigen::Vector3f X = Eigen::Vector3f::UnitX(), Y = Eigen::Vector3f::UnitY(), Z = Eigen::Vector3f::UnitZ();
  addPlane(pts, lo, X, Z, size.x(), size.z(), step, phase);
  addPlane(pts, lo + size.y() * Y, X, Z, size.x(), size.z(), step, phase);
  addPlane(pts, lo, Y, Z, size.y(), size.z(), step, phase);
  addPlane(pts, lo + size.x() * X, Y, Z, size.y(), size.z(), step, phase);
  addPlane(pts, lo + size.z() * Z, X, Y, size.x(), size.y(), step, phase);
}

/// A 30 x 20 m yard: floor, four 4 m walls, a few boxes of different sizes.
inline std::vector<Eigen::Vector3f> yard(float step, float phase = 0.f) {
  std::vector<Eigen::Vector3f> p;
  const Eigen::Vector3f X = Eigen::Vector3f::UnitX(), Y = Eigen::Vector3f::UnitY(), Z = Eigen::Vector3f::UnitZ();
  addPlane(p, {-15, -10, 0}, X, Y, 30, 20, step, phase);
  addPlane(p, {-15, -10, 0}, X, Z, 30, 4, step, phase);
  addPlane(p, {-15, 10, 0}, X, Z, 30, 4, step, phase);
  addPlane(p, {-15, -10, 0}, Y, Z, 20, 4, step, phase);
  addPlane(p, {15, -10, 0}, Y, Z, 20, 4, step, phase);
  addBox(p, {3, 2, 0}, {2, 1.5f, 1.2f}, step, phase);
  addBox(p, {-6, -4, 0}, {1, 3, 2.5f}, step, phase);
  addBox(p, {-2, 5, 0}, {4, 1, 0.8f}, step, phase);
  addBox(p, {8, -6, 0}, {1.5f, 1.5f, 3}, step, phase);
  return p;
}

/// A corridor along x: floor and two walls at y = +-2 m, 3 m high, `length` long.
/// Nothing constrains translation along x.
inline std::vector<Eigen::Vector3f> corridor(float length, float step, float phase = 0.f) {
  std::vector<Eigen::Vector3f> p;
  const Eigen::Vector3f X = Eigen::Vector3f::UnitX(), Y = Eigen::Vector3f::UnitY(), Z = Eigen::Vector3f::UnitZ();
  addPlane(p, {-length / 2, -2, 0}, X, Y, length, 4, step, phase);
  addPlane(p, {-length / 2, -2, 0}, X, Z, length, 3, step, phase);
  addPlane(p, {-length / 2, 2, 0}, X, Z, length, 3, step, phase);
  return p;
}

/// The scene points within max_range of the sensor at T_world_sensor, in the sensor frame, with noise.
inline Cloud3 observe(const std::vector<Eigen::Vector3f>& world, const Eigen::Isometry3d& T_world_sensor,
                      float max_range, float noise_sigma = 0.f, unsigned seed = 1) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> n(0.f, noise_sigma);
  const Eigen::Isometry3f T = T_world_sensor.inverse().cast<float>();
  std::vector<Eigen::Vector3f> kept;
  for (const auto& w : world) {
    Eigen::Vector3f s = T * w;
    if (s.norm() > max_range) continue;
    if (noise_sigma > 0) s += Eigen::Vector3f(n(rng), n(rng), n(rng));
    kept.push_back(s);
  }
  Cloud3 c;
  c.xyz.resize(3, Eigen::Index(kept.size()));
  for (std::size_t i = 0; i < kept.size(); ++i) c.xyz.col(Eigen::Index(i)) = kept[i];
  return c;
}

inline Eigen::Matrix3Xf toMatrix(const std::vector<Eigen::Vector3f>& pts) {
  Eigen::Matrix3Xf m(3, Eigen::Index(pts.size()));
  for (std::size_t i = 0; i < pts.size(); ++i) m.col(Eigen::Index(i)) = pts[i];
  return m;
}

inline Eigen::Isometry3d pose(double x, double y, double z, double roll_deg, double pitch_deg, double yaw_deg) {
  const double k = M_PI / 180.0;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = (Eigen::AngleAxisd(yaw_deg * k, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(pitch_deg * k, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(roll_deg * k, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  T.translation() = Eigen::Vector3d(x, y, z);
  return T;
}

inline double translationError(const Eigen::Isometry3d& A, const Eigen::Isometry3d& B) {
  return (A.translation() - B.translation()).norm();
}
inline double rotationErrorDeg(const Eigen::Isometry3d& A, const Eigen::Isometry3d& B) {
  return Eigen::AngleAxisd(A.rotation().transpose() * B.rotation()).angle() * 180.0 / M_PI;
}

/// A ray-cast VLP-16 in a box world: the yard is an open-topped room, boxes are
/// solid. 16 rings from -15 to +15 deg, `azimuth_steps` firings per turn,
/// clockwise from +x like a Velodyne, one 0.1 s sweep ending at the stamp; the
/// sensor moves with `motion` during the sweep (T_world_sensor(t) = T_world_sensor * motion(t)).
struct BoxWorld {
  Eigen::AlignedBox3d room{Eigen::Vector3d(-15, -10, 0), Eigen::Vector3d(15, 10, 4)};
  std::vector<Eigen::AlignedBox3d> boxes{
      {Eigen::Vector3d(3, 2, 0), Eigen::Vector3d(5, 3.5, 1.2)},   {Eigen::Vector3d(-6, -4, 0), Eigen::Vector3d(-5, -1, 2.5)},
      {Eigen::Vector3d(-2, 5, 0), Eigen::Vector3d(2, 6, 0.8)},    {Eigen::Vector3d(8, -6, 0), Eigen::Vector3d(9.5, -4.5, 3)},
      {Eigen::Vector3d(-11, 4, 0), Eigen::Vector3d(-10.5, 4.5, 3)}, {Eigen::Vector3d(11, 6, 0), Eigen::Vector3d(11.3, 6.3, 2)}};
};

/// Distance along the ray to the world, or a negative number for no return.
inline double castRay(const BoxWorld& w, const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  double best = -1;
  // Leaving the room (inside-out): the smallest positive exit distance, not through the open top.
  double t_exit = 1e9;
  int axis = -1;
  for (int a = 0; a < 3; ++a) {
    if (std::abs(d(a)) < 1e-12) continue;
    const double t = ((d(a) > 0 ? w.room.max()(a) : w.room.min()(a)) - o(a)) / d(a);
    if (t > 0 && t < t_exit) { t_exit = t; axis = a; }
  }
  if (!(axis == 2 && d.z() > 0)) best = t_exit;
  for (const auto& b : w.boxes) {
    double t0 = 0, t1 = 1e9;
    bool hit = true;
    for (int a = 0; a < 3 && hit; ++a) {
      if (std::abs(d(a)) < 1e-12) { hit = o(a) >= b.min()(a) && o(a) <= b.max()(a); continue; }
      double ta = (b.min()(a) - o(a)) / d(a), tb = (b.max()(a) - o(a)) / d(a);
      if (ta > tb) std::swap(ta, tb);
      t0 = std::max(t0, ta);
      t1 = std::min(t1, tb);
      hit = t0 <= t1;
    }
    if (hit && t0 > 0 && (best < 0 || t0 < best)) best = t0;
  }
  return best;
}

template <class Motion>
Cloud3 scanVlp16(const BoxWorld& w, const Eigen::Isometry3d& T_world_sensor, const Motion& motion, int azimuth_steps = 1800,
                 float noise_sigma = 0.f, unsigned seed = 1) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0.0, noise_sigma);
  std::vector<Eigen::Vector3f> pts;
  std::vector<float> times;
  std::vector<std::uint8_t> rings;
  for (int k = 0; k < azimuth_steps; ++k) {
    const double t = -0.1 + 0.1 * double(k) / azimuth_steps;
    const Eigen::Isometry3d T = T_world_sensor * motion(t);
    const double az = -2 * M_PI * double(k) / azimuth_steps;
    for (int r = 0; r < 16; ++r) {
      const double el = (-15.0 + 2.0 * r) * M_PI / 180.0;
      const Eigen::Vector3d d_s(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
      const double range = castRay(w, T.translation(), T.rotation() * d_s);
      if (range < 0 || range > 100) continue;
      pts.push_back(((range + (noise_sigma > 0 ? n(rng) : 0.0)) * d_s).cast<float>());
      times.push_back(float(t));
      rings.push_back(std::uint8_t(r));
    }
  }
  Cloud3 c;
  c.xyz.resize(3, Eigen::Index(pts.size()));
  for (std::size_t i = 0; i < pts.size(); ++i) c.xyz.col(Eigen::Index(i)) = pts[i];
  c.time_s = times;
  c.ring = rings;
  return c;
}
inline Cloud3 scanVlp16(const BoxWorld& w, const Eigen::Isometry3d& T_world_sensor, float noise_sigma = 0.f) {
  return scanVlp16(w, T_world_sensor, [](double) { return Eigen::Isometry3d::Identity(); }, 1800, noise_sigma);
}

}  // namespace slamnav::odometry3d::test
