// A simulated robot base for tests and dry runs: sim::DiffDriveRobot kinematics
// (velocity and acceleration limits) behind the MotionCommandSink interface,
// advanced by the caller.
#pragma once

#include <mutex>

#include "slamnav/live/MotionCommandSink.h"
#include "slamnav/sim/DiffDriveRobot.h"

namespace slamnav::live {

class SimBase : public MotionCommandSink {
 public:
  explicit SimBase(const sim::DiffDriveLimits& limits = {}, const common::Pose2& start = {});

  void setVelocity(double v_mps, double w_radps) override;
  void stop(bool emergency) override;
  BaseOdometry odometry() const override;

  /// Advance the simulation by dt; `now_s` stamps the odometry.
  void advance(double dt_s, double now_s);
  int stops() const;
  int emergencyStops() const;
  double commandedV() const;

 private:
  mutable std::mutex mutex_;
  sim::DiffDriveRobot robot_;
  double now_s_ = 0;
  int stops_ = 0, emergency_stops_ = 0;
};

}  // namespace slamnav::live
