#include "slamnav/control/RotateInPlace.h"

#include <algorithm>
#include <cmath>

namespace slamnav::control {

Velocity2 rotateTowards(double e, const Velocity2& current, const RotateParams& p) {
  const double mag = std::min({p.max_w_radps, p.gain_per_s * std::abs(e), std::sqrt(2.0 * p.acc_w_radps2 * std::abs(e))});
  const double target = std::copysign(std::max(mag, p.min_w_radps), e);
  const double dw = p.acc_w_radps2 * p.period_s, dv = p.acc_v_mps2 * p.period_s;
  const double v = current.v_mps > 0 ? std::max(0.0, current.v_mps - dv) : std::min(0.0, current.v_mps + dv);
  return {v, std::clamp(target, current.w_radps - dw, current.w_radps + dw)};
}

}  // namespace slamnav::control
