// Dynamic Window Approach local controller (Fox, Burgard, Thrun 1997) with
// DWB-style critics. One call per control cycle:
//   1. the window of velocities reachable within one period,
//   2. a constant-velocity rollout per sample,
//   3. drop rollouts that touch the costmap's inscribed zone or the raw scan,
//   4. score the rest with the weighted critics, send the cheapest.
#pragma once

#include "slamnav/planning/GridDistanceField.h"

#include <Eigen/Core>
#include <string>
#include <vector>

#include "slamnav/control/Critic.h"
#include "slamnav/control/CriticParams.h"
#include "slamnav/control/DwaParams.h"
#include "slamnav/control/Trajectory.h"
#include "slamnav/planning/Costmap.h"
#include "slamnav/planning/Footprint.h"

namespace slamnav::control {

struct ControlInput {
  common::Pose2 T_map_base;
  Velocity2 current;                                ///< measured (odometry) velocity
  const std::vector<Eigen::Vector2d>& path_map;     ///< global path to follow
  const planning::Costmap& costmap;                 ///< map frame, dynamic layer applied
  const std::vector<Eigen::Vector2d>& scan_points_base;  ///< raw obstacle points now
  const planning::GridDistanceField* goal_field = nullptr;  ///< travel distance to the goal (optional)
  double max_v_mps = 0;  ///< > 0: speed cap of this cycle below DwaParams::max_v_mps (approaching a goal)
};

enum class ControlStatus { Ok, NoLegalTrajectory, EmptyPath };
std::string toString(ControlStatus s);

struct ControlResult {
  ControlStatus status = ControlStatus::EmptyPath;
  Velocity2 cmd;       ///< braking when no trajectory is legal
  Trajectory best;     ///< the chosen rollout (empty poses when none)
  double best_cost = 0;
  std::size_t evaluated = 0, legal = 0;
  bool escaped = false;  ///< legal only with the exact footprint (DwaParams::escape_scan_margin_m)
};

class DwaController {
 public:
  DwaController(const DwaParams& dwa, const CriticParams& critics, const planning::Footprint& footprint);

  ControlResult computeCommand(const ControlInput& in);
  const DwaParams& params() const { return dwa_; }

 private:
  DwaParams dwa_;
  CriticList critics_;
  planning::Footprint footprint_;
};

/// Index of the path point nearest to p.
std::size_t closestPathIndex(const std::vector<Eigen::Vector2d>& path, const Eigen::Vector2d& p);

}  // namespace slamnav::control
