// Highest costmap cost under the rollout, over 252: keeps the robot off the
// inflated band near obstacles (legality itself is the collision checker's).
#pragma once

#include "slamnav/control/Critic.h"

namespace slamnav::control {

class ClearanceCritic : public Critic {
 public:
  explicit ClearanceCritic(double weight) : Critic(weight) {}
  std::string name() const override { return "clearance"; }
  void prepare(const CriticContext& ctx) override { costmap_ = &ctx.costmap; }
  double score(const Trajectory& t) const override;

 private:
  const planning::Costmap* costmap_ = nullptr;
};

}  // namespace slamnav::control
