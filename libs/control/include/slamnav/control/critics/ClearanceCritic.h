// Highest costmap cost under the rollout, over 252: keeps the robot off the
// inflated band near obstacles (legality itself is the collision checker's).
// Costs up to the goal's own cost are free: whoever chose the goal accepted
// them, and charging them makes the robot stall short of a goal near furniture.
#pragma once

#include "slamnav/control/Critic.h"

namespace slamnav::control {

class ClearanceCritic : public Critic {
 public:
  explicit ClearanceCritic(double weight) : Critic(weight) {}
  std::string name() const override { return "clearance"; }
  void prepare(const CriticContext& ctx) override;
  double score(const Trajectory& t) const override;

 private:
  const planning::Costmap* costmap_ = nullptr;
  int accepted_cost_ = 0;  ///< the goal's cost when the goal is within the rollouts' reach
};

}  // namespace slamnav::control
