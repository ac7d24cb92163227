// Prefer fast progress: (max_v - v) / max_v. Unlike the seed's 0.2 (v + 0.5|w|)
// it does not reward turning, which made spinning look like progress.
#pragma once

#include "slamnav/control/Critic.h"

namespace slamnav::control {

class SpeedCritic : public Critic {
 public:
  explicit SpeedCritic(double weight) : Critic(weight) {}
  std::string name() const override { return "speed"; }
  void prepare(const CriticContext& ctx) override { max_v_ = ctx.dwa.max_v_mps; }
  double score(const Trajectory& t) const override { return (max_v_ - t.cmd.v_mps) / max_v_; }

 private:
  double max_v_ = 1.0;
};

}  // namespace slamnav::control
