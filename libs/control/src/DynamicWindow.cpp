// Window, sampling and braking under acceleration limits.
#include "slamnav/control/DynamicWindow.h"

#include <algorithm>
#include <cmath>

namespace slamnav::control {

VelocityWindow dynamicWindow(const Velocity2& c, const DwaParams& p) {
  const double dv = p.acc_v_mps2 * p.control_period_s, dw = p.acc_w_radps2 * p.control_period_s;
  VelocityWindow w;
  w.v_lo = std::clamp(c.v_mps - dv, p.min_v_mps, p.max_v_mps);
  w.v_hi = std::clamp(c.v_mps + dv, p.min_v_mps, p.max_v_mps);
  w.w_lo = std::clamp(c.w_radps - dw, -p.max_w_radps, p.max_w_radps);
  w.w_hi = std::clamp(c.w_radps + dw, -p.max_w_radps, p.max_w_radps);
  return w;
}

std::vector<Velocity2> sampleWindow(const VelocityWindow& w, const DwaParams& p) {
  std::vector<double> ws;
  for (int j = 0; j < p.w_samples; ++j)
    ws.push_back(p.w_samples == 1 ? 0.5 * (w.w_lo + w.w_hi) : w.w_lo + (w.w_hi - w.w_lo) * j / (p.w_samples - 1));
  if (w.w_lo < 0 && w.w_hi > 0) ws.push_back(0.0);  // exact straight driving
  std::vector<Velocity2> out;
  out.reserve(ws.size() * p.v_samples);
  for (int i = 0; i < p.v_samples; ++i) {
    const double v = p.v_samples == 1 ? w.v_hi : w.v_lo + (w.v_hi - w.v_lo) * i / (p.v_samples - 1);
    for (double wz : ws) out.push_back({v, wz});
  }
  return out;
}

Velocity2 brakingCommand(const Velocity2& c, const DwaParams& p) {
  const double dv = p.acc_v_mps2 * p.control_period_s, dw = p.acc_w_radps2 * p.control_period_s;
  const auto towardZero = [](double x, double d) { return x > 0 ? std::max(0.0, x - d) : std::min(0.0, x + d); };
  return {towardZero(c.v_mps, dv), towardZero(c.w_radps, dw)};
}

}  // namespace slamnav::control
