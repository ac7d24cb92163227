// Preintegrated IMU increments between two keyframes i and j (Forster et al.,
// T-RO 2017, eqs. 35-38): gravity-free dR, dv, dp in frame b_i, their 9x9
// covariance (order dphi, dv, dp; eqs. 62-63) and the bias Jacobians (App. B),
// all for the linearisation bias bias_lin. Pure functions over the struct.
#pragma once

#include <Eigen/Core>

#include "slamnav/imu/ImuParams.h"
#include "slamnav/imu/ImuTypes.h"

namespace slamnav::imu {

using Matrix9d = Eigen::Matrix<double, 9, 9>;

struct PreintegratedImu {
  ImuBias bias_lin;  ///< bias the increments were integrated with
  double dt_s = 0.0;
  Eigen::Matrix3d dR = Eigen::Matrix3d::Identity();
  Eigen::Vector3d dv = Eigen::Vector3d::Zero();
  Eigen::Vector3d dp = Eigen::Vector3d::Zero();
  Matrix9d covariance = Matrix9d::Zero();
  Eigen::Matrix3d dR_dbg = Eigen::Matrix3d::Zero();  ///< right-perturbation: dR(bg+d) ~ dR Exp(dR_dbg d)
  Eigen::Matrix3d dv_dbg = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d dv_dba = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d dp_dbg = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d dp_dba = Eigen::Matrix3d::Zero();
};

/// Increments alone (e.g. after a bias correction).
struct ImuIncrements {
  Eigen::Matrix3d dR = Eigen::Matrix3d::Identity();
  Eigen::Vector3d dv = Eigen::Vector3d::Zero();
  Eigen::Vector3d dp = Eigen::Vector3d::Zero();
};

/// One interval of length dt_s whose measured rate and specific force are the
/// means of its two end samples (midpoint rule; the rotation for the
/// acceleration is taken at mid-interval). Jacobians and covariance are exact
/// derivatives of this discrete scheme; noise densities are discretised as
/// sigma^2 / dt (Forster eq. 47 ff.).
PreintegratedImu integrateInterval(const PreintegratedImu& pre, const Eigen::Vector3d& gyro_mean_radps,
                                   const Eigen::Vector3d& accel_mean_mps2, double dt_s,
                                   const ImuNoiseParams& noise);

/// First-order bias update without re-integration (Forster eq. 44).
ImuIncrements correctedIncrements(const PreintegratedImu& pre, const ImuBias& bias);

/// State at j from the state at i (Forster eq. 33) with gravity g_w = (0,0,-g),
/// using the increments corrected to `bias`.
NavState predict(const NavState& state_i, const PreintegratedImu& pre, const ImuBias& bias,
                 double gravity_mps2);
/// predict() at the linearisation bias.
inline NavState predict(const NavState& state_i, const PreintegratedImu& pre, double gravity_mps2) {
  return predict(state_i, pre, pre.bias_lin, gravity_mps2);
}

}  // namespace slamnav::imu
