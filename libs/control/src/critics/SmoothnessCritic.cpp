#include "slamnav/control/critics/SmoothnessCritic.h"

#include <cmath>

namespace slamnav::control {

void SmoothnessCritic::prepare(const CriticContext& ctx) {
  reference_ = last_.value_or(ctx.current);
  dv_max_ = ctx.dwa.max_v_mps - ctx.dwa.min_v_mps;
  dw_max_ = 2.0 * ctx.dwa.max_w_radps;
}

double SmoothnessCritic::score(const Trajectory& t) const {
  return 0.5 * std::abs(t.cmd.v_mps - reference_.v_mps) / dv_max_ +
         0.5 * std::abs(t.cmd.w_radps - reference_.w_radps) / dw_max_;
}

}  // namespace slamnav::control
