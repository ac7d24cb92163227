// Distance to the carrot (the path point lookahead_m ahead of the robot, or
// the goal when closer) from a point forward_m ahead of the rollout's end,
// over lookahead_m. The forward point makes heading count: turning in place
// towards the carrot lowers the cost, so a path behind the robot is found.
// With metric "grid" and a distance field from the goal in the context, the
// cost is the travel distance over the costmap instead: (D(forward point) -
// D(robot) + R) / lookahead, clamped to [0, R / lookahead + 1] (unreachable =
// the upper bound), R = max(lookahead, max_v * sim_time + forward_m): the
// fastest rollout's progress still counts, and rollouts into an obstacle
// corner do not look like progress.
#pragma once

#include "slamnav/control/Critic.h"

namespace slamnav::control {

class GoalDistanceCritic : public Critic {
 public:
  GoalDistanceCritic(double weight, double lookahead_m, double forward_m, bool grid_metric = false)
      : Critic(weight), lookahead_m_(lookahead_m), forward_m_(forward_m), grid_metric_(grid_metric) {}
  std::string name() const override { return "goal_distance"; }
  void prepare(const CriticContext& ctx) override;
  double score(const Trajectory& t) const override;

 private:
  double lookahead_m_, forward_m_;
  bool grid_metric_;
  Eigen::Vector2d carrot_ = Eigen::Vector2d::Zero();
  const planning::GridDistanceField* field_ = nullptr;  ///< this cycle's, when used
  double robot_distance_m_ = 0;
  double reach_m_ = 0;  ///< progress that costs 0: max(lookahead, max_v * sim_time + forward)
};

/// Index of the path point lookahead_m of arc length after `from` (or the last).
std::size_t carrotIndex(const std::vector<Eigen::Vector2d>& path, std::size_t from, double lookahead_m);

}  // namespace slamnav::control
