#include "slamnav/control/RotateInPlace.h"

#include <algorithm>
#include <cmath>

namespace slamnav::control {

Velocity2 rotateTowards(double e, double current_w, const RotateParams& p) {
  const double mag = std::min({p.max_w_radps, p.gain_per_s * std::abs(e), std::sqrt(2.0 * p.acc_w_radps2 * std::abs(e))});
  const double target = std::copysign(std::max(mag, p.min_w_radps), e);
  const double dw = p.acc_w_radps2 * p.period_s;
  return {0.0, std::clamp(target, current_w - dw, current_w + dw)};
}

}  // namespace slamnav::control
