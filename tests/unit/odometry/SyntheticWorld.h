// Test helper: a world of line segments, ray-cast scans from a pose, and
// densely sampled wall points (exact geometry, no sensor noise).
#pragma once

#include <cmath>
#include <limits>
#include <vector>

#include "slamnav/odometry/Scan.h"

namespace slamnav::odometry::test {

struct Segment {
  Eigen::Vector2d a, b;
};
using World = std::vector<Segment>;

/// A 10 x 8 m room with an inner pillar and a notch, asymmetric on purpose.
inline World room() {
  auto box = [](double x0, double y0, double x1, double y1, World& w) {
    w.push_back({{x0, y0}, {x1, y0}});
    w.push_back({{x1, y0}, {x1, y1}});
    w.push_back({{x1, y1}, {x0, y1}});
    w.push_back({{x0, y1}, {x0, y0}});
  };
  World w;
  w.push_back({{-5, -4}, {5, -4}});
  w.push_back({{5, -4}, {5, 1}});
  w.push_back({{5, 1}, {3.5, 1}});
  w.push_back({{3.5, 1}, {3.5, 4}});
  w.push_back({{3.5, 4}, {-5, 4}});
  w.push_back({{-5, 4}, {-5, -4}});
  box(1.0, -2.0, 1.6, -1.2, w);
  box(-3.0, 1.5, -2.2, 2.0, w);
  return w;
}

/// Two parallel walls 2 m apart, 200 m long: nothing constrains motion along x.
inline World corridor() { return {{{-100, -1}, {100, -1}}, {{-100, 1}, {100, 1}}}; }

/// Ranges hit from T_world_base over `fov_rad` with n beams (laser at base).
inline Points2 castScan(const World& w, const common::Pose2& T_world_base, int n, double fov_rad,
                        double max_range = 30.0) {
  Points2 out;
  for (int i = 0; i < n; ++i) {
    const double a = -0.5 * fov_rad + fov_rad * i / double(n - 1);
    const double g = T_world_base.yaw + a;
    const Eigen::Vector2d o = T_world_base.translation(), d(std::cos(g), std::sin(g));
    double best = std::numeric_limits<double>::infinity();
    for (const auto& s : w) {
      const Eigen::Vector2d e = s.b - s.a;
      const double den = d.x() * (-e.y()) - d.y() * (-e.x());
      if (std::abs(den) < 1e-12) continue;
      const Eigen::Vector2d r = s.a - o;
      const double t = (r.x() * (-e.y()) - r.y() * (-e.x())) / den;
      const double u = (d.x() * r.y() - d.y() * r.x()) / den;
      if (t > 0 && u >= 0 && u <= 1) best = std::min(best, t);
    }
    if (best < max_range) out.push_back(Eigen::Vector2d(best * std::cos(a), best * std::sin(a)));
  }
  return out;
}

/// Points every `step_m` along every wall, in the world frame.
inline Points2 sampleWalls(const World& w, double step_m) {
  Points2 out;
  for (const auto& s : w) {
    const double len = (s.b - s.a).norm();
    const int n = std::max(1, int(len / step_m));
    for (int i = 0; i <= n; ++i) out.push_back(s.a + (s.b - s.a) * (double(i) / n));
  }
  return out;
}

}  // namespace slamnav::odometry::test
