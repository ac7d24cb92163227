// The IMU factor between keyframes i and j (Forster et al. 2017, eq. 45 and
// the Jacobians after it): a 15-dim error [r_dR r_dv r_dp r_bg r_ba] and its
// information from the preintegrated covariance plus the bias random walk.
// Tangent conventions: R <- R Exp(dphi), p <- p + dp, v <- v + dv (world),
// bias <- bias + db; state order [dphi dp dv], bias order [dbg dba].
#pragma once

#include <Eigen/Core>

#include "slamnav/imu/ImuParams.h"
#include "slamnav/imu/ImuTypes.h"
#include "slamnav/imu/PreintegratedImu.h"

namespace slamnav::imu {

using Vector15d = Eigen::Matrix<double, 15, 1>;
using Matrix15d = Eigen::Matrix<double, 15, 15>;
using Vector9d = Eigen::Matrix<double, 9, 1>;
using Vector6d = Eigen::Matrix<double, 6, 1>;

struct ImuFactorEnds {
  NavState state_i, state_j;
  ImuBias bias_i, bias_j;
};

struct ImuLinearization {
  Vector15d r = Vector15d::Zero();
  Eigen::Matrix<double, 15, 9> J_state_i = Eigen::Matrix<double, 15, 9>::Zero();
  Eigen::Matrix<double, 15, 6> J_bias_i = Eigen::Matrix<double, 15, 6>::Zero();
  Eigen::Matrix<double, 15, 9> J_state_j = Eigen::Matrix<double, 15, 9>::Zero();
  Eigen::Matrix<double, 15, 6> J_bias_j = Eigen::Matrix<double, 15, 6>::Zero();
};

/// Error of the measured increments (corrected to bias_i) against the ends.
Vector15d imuResidual(const ImuFactorEnds& x, const PreintegratedImu& pre, double gravity_mps2);
/// Residual and analytic Jacobians with respect to the tangents above.
ImuLinearization linearizeImuResidual(const ImuFactorEnds& x, const PreintegratedImu& pre, double gravity_mps2);
/// blockdiag(covariance^-1, (sigma_bg_rw^2 dt I)^-1, (sigma_ba_rw^2 dt I)^-1).
Matrix15d imuInformation(const PreintegratedImu& pre, const ImuNoiseParams& noise);

/// x <+> delta with the conventions above (delta = [dphi dp dv]).
NavState retract(const NavState& x, const Vector9d& delta);
ImuBias retract(const ImuBias& b, const Vector6d& delta);

}  // namespace slamnav::imu
