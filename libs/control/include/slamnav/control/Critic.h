// A trajectory critic, Nav2-DWB style lifecycle: prepare() once per cycle with
// the inputs, score() each legal trajectory (a cost >= 0, lower is better,
// normalised to about [0, 1] so weights compare), debrief() with the command
// finally sent (where stateful critics remember it).
#pragma once

#include "slamnav/planning/GridDistanceField.h"

#include <Eigen/Core>
#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "slamnav/common/Pose2.h"
#include "slamnav/control/DwaParams.h"
#include "slamnav/control/Trajectory.h"
#include "slamnav/planning/Costmap.h"

namespace slamnav::control {

/// What every critic may look at in one cycle (references valid during the cycle).
struct CriticContext {
  const common::Pose2& T_map_base;
  const Velocity2& current;
  const std::vector<Eigen::Vector2d>& path_map;  ///< global path, start to goal
  const planning::Costmap& costmap;
  const DwaParams& dwa;
  std::size_t closest_index = 0;  ///< path point nearest to the robot
  const planning::GridDistanceField* goal_field = nullptr;  ///< travel distance to the goal (may be null)
};

class Critic {
 public:
  explicit Critic(double weight) : weight_(weight) {}
  virtual ~Critic() = default;
  virtual std::string name() const = 0;
  virtual void prepare(const CriticContext&) {}
  virtual double score(const Trajectory& t) const = 0;
  virtual void debrief(const Velocity2& /*sent*/) {}
  double weight() const { return weight_; }

 private:
  double weight_;
};

using CriticList = std::vector<std::unique_ptr<Critic>>;

/// Arc length the path and goal critics look along the path: the carrot
/// distance, or the farthest a rollout at the top speed gets when that is
/// farther (else every rollout beyond the carrot looks off the path and a fast
/// robot is held near lookahead / sim_time; measured 0.77 of a 1 m/s top speed).
inline double criticHorizonM(const DwaParams& dwa, double lookahead_m) {
  return std::max(lookahead_m, dwa.max_v_mps * dwa.sim_time_s);
}

}  // namespace slamnav::control
