// The wheel odometry of a run: the planar odometry pose of the base (x, y, yaw
// in the odometry's own frame, as CObservationOdometry / CARMEN ODOM give it)
// at increasing stamps. increment(t0, t1) is the planar motion of the base
// between two times, in the base frame at t0 (interpolated on SE(2) between
// readings); it needs readings bracketing both times with no gap longer than
// max_gap_s between them. Non-increasing or non-finite readings are dropped.
#pragma once

#include <deque>
#include <optional>
#include <string>

#include "slamnav/common/Pose2.h"

namespace slamnav::slam3d {

class WheelOdometryBuffer {
 public:
  explicit WheelOdometryBuffer(double max_gap_s) : max_gap_s_(max_gap_s) {}

  /// Returns the problem (one line) when the reading was dropped.
  std::optional<std::string> add(double stamp_s, const common::Pose2& odometry);
  /// Planar motion T_{t0}_{t1} of the base; nullopt when the readings do not cover [t0, t1].
  std::optional<common::Pose2> increment(double t0_s, double t1_s) const;
  /// Forget readings older than t (keeps one before it).
  void dropBefore(double t_s);
  bool empty() const { return readings_.empty(); }
  std::size_t dropped() const { return dropped_; }

 private:
  std::optional<common::Pose2> at(double t_s) const;

  struct Reading {
    double stamp_s;
    common::Pose2 pose;
  };
  double max_gap_s_;
  std::deque<Reading> readings_;
  std::size_t dropped_ = 0;
};

}  // namespace slamnav::slam3d
