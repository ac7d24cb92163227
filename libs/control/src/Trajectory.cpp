// Constant-velocity unicycle rollout: one exact arc increment, composed.
#include "slamnav/control/Trajectory.h"

#include <cmath>

namespace slamnav::control {

Trajectory rollout(const common::Pose2& T_map_base, const Velocity2& cmd, double duration_s, double dt_s) {
  Trajectory t;
  t.cmd = cmd;
  t.dt_s = dt_s;
  const int steps = static_cast<int>(std::ceil(duration_s / dt_s - 1e-9));
  // Increment of one step in the body frame: chord of the arc (exact for constant v, w).
  const double dth = cmd.w_radps * dt_s;
  const double s = std::abs(dth) < 1e-9 ? 1.0 - dth * dth / 6.0 : std::sin(dth) / dth;
  const double c = std::abs(dth) < 1e-9 ? dth / 2.0 : (1.0 - std::cos(dth)) / dth;
  const common::Pose2 step(cmd.v_mps * dt_s * s, cmd.v_mps * dt_s * c, dth);
  t.poses.reserve(steps);
  common::Pose2 T = T_map_base;
  for (int k = 0; k < steps; ++k) t.poses.push_back(T = T * step);
  return t;
}

}  // namespace slamnav::control
