// Rotate-in-place command towards a heading error that can stop on it: the
// yaw rate is limited by sqrt(2 a |e|) (stopping distance), a gain, the
// maximum rate and the acceleration from the current rate; any forward speed
// left over is braked within the linear acceleration limit.
#pragma once

#include "slamnav/config/Field.h"
#include "slamnav/control/Trajectory.h"

namespace slamnav::control {

struct RotateParams {
  double max_w_radps = 1.0;
  double min_w_radps = 0.1;  ///< below this the base does not turn (deadband)
  double acc_w_radps2 = 2.0;
  double acc_v_mps2 = 0.8;   ///< for braking the forward speed
  double gain_per_s = 2.0;   ///< w = gain * error far from the limits
  double period_s = 0.1;

  template <class V>
  void visit(V& v) {
    v.field("max_w_radps", max_w_radps, "highest yaw rate", config::positive());
    v.field("min_w_radps", min_w_radps, "lowest effective yaw rate", config::nonNegative());
    v.field("acc_w_radps2", acc_w_radps2, "yaw acceleration limit", config::positive());
    v.field("acc_v_mps2", acc_v_mps2, "linear acceleration limit (braking)", config::positive());
    v.field("gain_per_s", gain_per_s, "proportional gain on the heading error", config::positive());
    v.field("period_s", period_s, "control period", config::positive());
  }
  void validate() const {
    if (min_w_radps > max_w_radps) throw config::InvalidParam("min_w_radps", "must not exceed max_w_radps");
  }
};

Velocity2 rotateTowards(double yaw_error_rad, const Velocity2& current, const RotateParams& p);

}  // namespace slamnav::control
