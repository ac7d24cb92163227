// Distance to the carrot (the path point lookahead_m ahead of the robot, or
// the goal when closer) from a point forward_m ahead of the rollout's end,
// over lookahead_m. The forward point makes heading count: turning in place
// towards the carrot lowers the cost, so a path behind the robot is found.
#pragma once

#include "slamnav/control/Critic.h"

namespace slamnav::control {

class GoalDistanceCritic : public Critic {
 public:
  GoalDistanceCritic(double weight, double lookahead_m, double forward_m)
      : Critic(weight), lookahead_m_(lookahead_m), forward_m_(forward_m) {}
  std::string name() const override { return "goal_distance"; }
  void prepare(const CriticContext& ctx) override;
  double score(const Trajectory& t) const override;

 private:
  double lookahead_m_, forward_m_;
  Eigen::Vector2d carrot_ = Eigen::Vector2d::Zero();
};

/// Index of the path point lookahead_m of arc length after `from` (or the last).
std::size_t carrotIndex(const std::vector<Eigen::Vector2d>& path, std::size_t from, double lookahead_m);

}  // namespace slamnav::control
