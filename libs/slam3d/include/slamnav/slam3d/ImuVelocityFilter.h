// The translation of each sweep's prediction from the IMU (LIO-SAM / FAST-LIO
// shape, reduced to what the front end needs): a linear Kalman filter on the
// IMU point's position and velocity in the odometry frame, propagated over
// each sweep interval with the preintegrated specific force and gravity,
// corrected by the registered position only along the directions the
// registration measured. Along a degenerate direction (a corridor's axis, the
// start of a run in front of a blank wall) nothing corrects it: the estimate
// there is IMU dead reckoning from a velocity the observed past pinned, not a
// constant-velocity continuation of poses the registration could not move.
// Pure: Eigen only.
#pragma once

#include <Eigen/Core>

#include "slamnav/imu/PreintegratedImu.h"

namespace slamnav::slam3d {

struct ImuVelocityFilterParams {
  /// Std of a registered position along a measured direction (m).
  double position_sigma_m = 0.02;
  /// What the preintegration does not model (accelerometer bias left after the static start, tilt
  /// error times g, the lever arm in fast turns) as white acceleration: density, m/s^2/sqrt(Hz).
  double unmodelled_accel_density = 0.05;
  /// Std of the velocity after a reset (a static start: the vehicle stands).
  double initial_velocity_sigma_mps = 0.05;
};

class ImuVelocityFilter {
 public:
  explicit ImuVelocityFilter(const ImuVelocityFilterParams& p = {}) : p_(p) {}

  /// Start at a known position and velocity (odometry frame) with this velocity std.
  void reset(const Eigen::Vector3d& position_m, const Eigen::Vector3d& velocity_mps, double velocity_sigma_mps);
  bool active() const { return active_; }
  void deactivate() { active_ = false; }

  /// Propagate over pre.dt_s: R0 = orientation (odom <- body) at the interval's start, g_odom =
  /// gravity in the odometry frame (m/s^2, pointing down), accel_noise_density from [imu_noise].
  /// Returns the predicted position. Requires active().
  Eigen::Vector3d predict(const Eigen::Matrix3d& R0, const imu::PreintegratedImu& pre, const Eigen::Vector3d& g_odom,
                          double accel_noise_density);
  /// Correct with a registered position; `unobserved` columns (odometry frame, any scale) span
  /// the directions the registration did not measure (0 columns: all measured); `covariance`
  /// (odometry frame) is the registration's own translation covariance, added to
  /// position_sigma_m^2 (a weakly constrained direction the registration did not flag counts little).
  void correct(const Eigen::Vector3d& position_m, const Eigen::Matrix3Xd& unobserved,
               const Eigen::Matrix3d& covariance = Eigen::Matrix3d::Zero());
  /// The same with the measurement's whole covariance given (no position_sigma_m added): e.g. a
  /// wheel odometry increment, planar (its normal unobserved), std a fraction of the distance.
  void correctWithCovariance(const Eigen::Vector3d& position_m, const Eigen::Matrix3Xd& unobserved,
                             const Eigen::Matrix3d& covariance);

  const Eigen::Vector3d& position() const { return p_m_; }
  const Eigen::Vector3d& velocity() const { return v_mps_; }
  Eigen::Matrix3d velocityCovariance() const { return P_.bottomRightCorner<3, 3>(); }
  Eigen::Matrix3d positionCovariance() const { return P_.topLeftCorner<3, 3>(); }

 private:
  ImuVelocityFilterParams p_;
  bool active_ = false;
  Eigen::Vector3d p_m_ = Eigen::Vector3d::Zero(), v_mps_ = Eigen::Vector3d::Zero();
  Eigen::Matrix<double, 6, 6> P_ = Eigen::Matrix<double, 6, 6>::Identity();
};

}  // namespace slamnav::slam3d
