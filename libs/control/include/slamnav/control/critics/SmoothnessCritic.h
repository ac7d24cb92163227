// Penalise command changes relative to the last command sent (remembered in
// debrief), each axis over its full range: a tie-breaker against jitter that
// never outweighs progress (over the window width it froze a robot at rest,
// since every acceleration then cost the full weight).
#pragma once

#include <optional>

#include "slamnav/control/Critic.h"

namespace slamnav::control {

class SmoothnessCritic : public Critic {
 public:
  explicit SmoothnessCritic(double weight) : Critic(weight) {}
  std::string name() const override { return "smoothness"; }
  void prepare(const CriticContext& ctx) override;
  double score(const Trajectory& t) const override;
  void debrief(const Velocity2& sent) override { last_ = sent; }

 private:
  std::optional<Velocity2> last_;
  Velocity2 reference_;
  double dv_max_ = 1, dw_max_ = 1;
};

}  // namespace slamnav::control
