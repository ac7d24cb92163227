// A simulated robot base for tests, dry runs and the closed loop without
// hardware: sim::DiffDriveRobot kinematics (velocity and acceleration limits)
// behind the MotionCommandSink interface, advanced by the caller (advance) or
// to a clock instant by whoever reads it (advanceTo: the main loop and the
// simulated devices' threads, under one lock).
// A live run publishes its simulated base by name (registerSimBase) so that
// the simulated devices MRPT's factory builds (CSlamnavSimLidar,
// CSlamnavSimOdometry: they get only INI text) can find the base they ride on.
#pragma once

#include <memory>
#include <mutex>
#include <string>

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
  /// Advance to the instant `now_s` (no-op when it is not later than the last one).
  void advanceTo(double now_s);
  /// Ground truth (world frame) and body velocity after advancing to `now_s`.
  struct Truth {
    common::Pose2 T_world_base;
    double v_mps = 0, w_radps = 0;
  };
  Truth truthAt(double now_s);
  int stops() const;
  int emergencyStops() const;
  double commandedV() const;

 private:
  mutable std::mutex mutex_;
  sim::DiffDriveRobot robot_;
  double now_s_ = 0;
  bool started_ = false;
  int stops_ = 0, emergency_stops_ = 0;
};

/// Publish / withdraw a simulated base under `name` (process-wide).
void registerSimBase(const std::string& name, std::shared_ptr<SimBase> base);
void unregisterSimBase(const std::string& name);
/// nullptr when nothing is published under `name`.
std::shared_ptr<SimBase> findSimBase(const std::string& name);

}  // namespace slamnav::live
