// Velocity commands and the constant-velocity rollouts DWA scores.
#pragma once

#include <vector>

#include "slamnav/common/Pose2.h"

namespace slamnav::control {

struct Velocity2 {
  double v_mps = 0;    ///< forward speed in the base frame
  double w_radps = 0;  ///< yaw rate
};

struct Trajectory {
  Velocity2 cmd;
  double dt_s = 0.1;
  std::vector<common::Pose2> poses;  ///< T_map_base at dt, 2 dt, ... (the start pose excluded)
};

/// Exact unicycle arcs at constant (v, w) from T_map_base for duration_s.
Trajectory rollout(const common::Pose2& T_map_base, const Velocity2& cmd, double duration_s, double dt_s);

}  // namespace slamnav::control
