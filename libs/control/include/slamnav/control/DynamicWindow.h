// The dynamic window (Fox, Burgard, Thrun 1997, §3.2): velocities reachable
// from the current one within one control period, clipped to the limits.
#pragma once

#include <vector>

#include "slamnav/control/DwaParams.h"
#include "slamnav/control/Trajectory.h"

namespace slamnav::control {

struct VelocityWindow {
  double v_lo = 0, v_hi = 0, w_lo = 0, w_hi = 0;
};

VelocityWindow dynamicWindow(const Velocity2& current, const DwaParams& p);

/// v_samples x w_samples grid over the window, both ends included; always
/// contains the velocities nearest to (v, 0), i.e. straight driving, when reachable.
std::vector<Velocity2> sampleWindow(const VelocityWindow& w, const DwaParams& p);

/// The strongest deceleration towards zero the limits allow in one period.
Velocity2 brakingCommand(const Velocity2& current, const DwaParams& p);

}  // namespace slamnav::control
