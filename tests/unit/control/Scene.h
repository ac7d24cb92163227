// Small worlds for the controller tests: a costmap from boxes, a unicycle step.
#pragma once

#include <random>
#include <vector>

#include "slamnav/control/Trajectory.h"
#include "slamnav/planning/InflationLayer.h"

namespace slamnav::control::scene {

/// w x h metres at 0.05 m, origin at (0, 0), free except the given boxes [x0, y0, x1, y1].
inline planning::OccupancyGrid boxes(double w_m, double h_m, const std::vector<Eigen::Vector4d>& boxes) {
  planning::GridGeometry g;
  g.width = static_cast<int>(w_m / 0.05), g.height = static_cast<int>(h_m / 0.05), g.resolution_m = 0.05;
  planning::OccupancyGrid grid(g, 0);
  for (const auto& b : boxes)
    for (int y = 0; y < g.height; ++y)
      for (int x = 0; x < g.width; ++x) {
        const Eigen::Vector2d c = g.cellCenter({x, y});
        if (c.x() >= b[0] && c.x() <= b[2] && c.y() >= b[1] && c.y() <= b[3]) grid.at(x, y) = 100;
      }
  return grid;
}

inline planning::Costmap costmapOf(const planning::OccupancyGrid& g, double radius_m) {
  planning::InflationParams p;
  p.inflation_radius_m = 0.8;
  return buildStaticCostmap(g, planning::Footprint::circle(radius_m), p);
}

/// Straight path sampled every 5 cm.
inline std::vector<Eigen::Vector2d> line(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  std::vector<Eigen::Vector2d> out;
  const int n = std::max(1, static_cast<int>((b - a).norm() / 0.05));
  for (int i = 0; i <= n; ++i) out.push_back(a + (b - a) * (double(i) / n));
  return out;
}

/// One perfect unicycle step.
inline common::Pose2 drive(const common::Pose2& T, const Velocity2& v, double dt) {
  return rollout(T, v, dt, dt).poses.back();
}

}  // namespace slamnav::control::scene
