// Differential-drive robot kinematics with velocity and acceleration limits,
// and a wheel-odometry estimate that drifts with configurable noise.
#pragma once

#include <cstdint>
#include <random>

#include "slamnav/common/Pose2.h"
#include "slamnav/config/Field.h"

namespace slamnav::sim {

struct DiffDriveLimits {
  double max_v_mps = 1.0;        ///< |forward speed|
  double max_w_degps = 90.0;     ///< |turn rate|
  double max_acc_mps2 = 1.0;     ///< |linear acceleration|
  double max_acc_degps2 = 180.0; ///< |angular acceleration|

  template <class V>
  void visit(V& v) {
    v.field("max_v_mps", max_v_mps, "largest forward/backward speed", config::positive());
    v.field("max_w_degps", max_w_degps, "largest turn rate", config::positive());
    v.field("max_acc_mps2", max_acc_mps2, "largest linear acceleration", config::positive());
    v.field("max_acc_degps2", max_acc_degps2, "largest angular acceleration", config::positive());
  }
};

/// Odometry error model: per step, the measured increment is the true one
/// plus zero-mean noise scaled by the distance and angle travelled, plus a
/// systematic yaw bias (a slightly wrong wheel base).
struct OdometryNoiseParams {
  double xy_std_per_m = 0.01;       ///< translation noise std per metre travelled
  double yaw_std_deg_per_m = 0.5;   ///< heading noise std per metre travelled
  double yaw_std_per_rad = 0.01;    ///< heading noise std per radian turned
  double yaw_bias_per_rad = 0.0;    ///< systematic heading error per radian turned
  std::uint32_t seed = 1;

  template <class V>
  void visit(V& v) {
    v.field("xy_std_per_m", xy_std_per_m, "translation noise std per metre", config::nonNegative());
    v.field("yaw_std_deg_per_m", yaw_std_deg_per_m, "heading noise std (deg) per metre", config::nonNegative());
    v.field("yaw_std_per_rad", yaw_std_per_rad, "heading noise std per radian turned", config::nonNegative());
    v.field("yaw_bias_per_rad", yaw_bias_per_rad, "systematic heading error per radian turned",
            config::between(-0.5, 0.5));
    v.field("seed", seed, "random seed of the odometry noise");
  }
  void validate() const {}
};

class DiffDriveRobot {
 public:
  DiffDriveRobot(const DiffDriveLimits& limits, const OdometryNoiseParams& noise, const common::Pose2& T_world_base);

  /// Desired body velocities; clamped to the limits, reached under the acceleration limits.
  void command(double v_mps, double w_radps);
  /// Advance by dt seconds (exact arc integration over the step).
  void step(double dt_s);
  /// The robot hit something solid: it stands still (the command stays).
  void halt() { v_ = w_ = 0; }
  /// Move the robot without the odometry noticing ("kidnapping"); it stands still after.
  void teleport(const common::Pose2& T_world_base) { T_world_base_ = T_world_base, v_ = w_ = cmd_v_ = cmd_w_ = 0; }

  const common::Pose2& T_world_base() const { return T_world_base_; }
  /// Dead-reckoning pose in the odometry frame (equal to world at start, then drifts).
  const common::Pose2& T_odom_base() const { return T_odom_base_; }
  double v() const { return v_; }
  double w() const { return w_; }
  double commandedV() const { return cmd_v_; }
  double commandedW() const { return cmd_w_; }
  double distanceTravelled() const { return distance_m_; }
  const DiffDriveLimits& limits() const { return limits_; }

 private:
  DiffDriveLimits limits_;
  OdometryNoiseParams noise_;
  common::Pose2 T_world_base_, T_odom_base_;
  double v_ = 0, w_ = 0, cmd_v_ = 0, cmd_w_ = 0, distance_m_ = 0;
  std::mt19937 rng_;
};

/// Pose after moving at constant (v, w) for dt from `T_a_b` (exact unicycle arc).
common::Pose2 integrateArc(const common::Pose2& T_a_b, double v_mps, double w_radps, double dt_s);

}  // namespace slamnav::sim
