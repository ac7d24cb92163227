// What slamnav needs from a robot base (a car's drive-by-wire, a diff-drive
// controller): velocity commands, stop, and its odometry. Implement this for a
// real base; SimBase implements it over the 2D simulator's kinematics.
#pragma once

#include "slamnav/common/Pose2.h"

namespace slamnav::live {

struct BaseOdometry {
  common::Pose2 T_odom_base;
  double v_mps = 0, w_radps = 0;  ///< measured, base frame
  double stamp_s = 0;
};

class MotionCommandSink {
 public:
  virtual ~MotionCommandSink() = default;
  virtual void setVelocity(double v_mps, double w_radps) = 0;
  /// emergency: brake as hard as the base allows.
  virtual void stop(bool emergency) = 0;
  virtual BaseOdometry odometry() const = 0;
};

}  // namespace slamnav::live
