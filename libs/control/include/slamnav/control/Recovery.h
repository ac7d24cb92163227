// Recovery behaviours (rotate, back up) as small state machines: start(),
// then step() once per cycle until it stops Running. Each step checks the
// commanded motion a short horizon ahead for collisions and obeys a time limit.
#pragma once

#include <string>

#include "slamnav/control/Trajectory.h"

namespace slamnav::control {

enum class RecoveryStatus { Running, Succeeded, Blocked, TimedOut };
std::string toString(RecoveryStatus s);

struct RecoveryStep {
  RecoveryStatus status = RecoveryStatus::Running;
  Velocity2 cmd;  ///< zero unless Running
};

}  // namespace slamnav::control
