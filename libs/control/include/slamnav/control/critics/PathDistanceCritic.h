// Offset of the rollout's end (or of its middle pose, when larger) from the local stretch of the global path
// (closest point to the carrot, or to the rollouts' reach when farther:
// criticHorizonM), over path_distance_scale_m.
#pragma once

#include "slamnav/control/Critic.h"

namespace slamnav::control {

class PathDistanceCritic : public Critic {
 public:
  PathDistanceCritic(double weight, double lookahead_m, double scale_m)
      : Critic(weight), lookahead_m_(lookahead_m), scale_m_(scale_m) {}
  std::string name() const override { return "path_distance"; }
  void prepare(const CriticContext& ctx) override;
  double score(const Trajectory& t) const override;

 private:
  double offset(const Eigen::Vector2d& p) const;  ///< distance to the local stretch
  double lookahead_m_, scale_m_;
  std::vector<Eigen::Vector2d> local_;  ///< path points the rollouts can reach
};

}  // namespace slamnav::control
