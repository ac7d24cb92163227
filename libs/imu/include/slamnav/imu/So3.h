// SO(3) helpers for preintegration: hat, Exp/Log and the right Jacobians,
// each with a small-angle branch (Forster et al. 2017, eqs. 3-8).
#pragma once

#include <Eigen/Core>

namespace slamnav::imu {

/// [v]x, the skew-symmetric matrix with [v]x w = v x w.
Eigen::Matrix3d skew(const Eigen::Vector3d& v);
/// Exp: rotation vector (rad) -> rotation matrix (Rodrigues).
Eigen::Matrix3d expSO3(const Eigen::Vector3d& phi);
/// Log: rotation matrix -> rotation vector with norm in [0, pi].
Eigen::Vector3d logSO3(const Eigen::Matrix3d& R);
/// Right Jacobian Jr(phi): Exp(phi + d) ~ Exp(phi) Exp(Jr(phi) d).
Eigen::Matrix3d rightJacobianSO3(const Eigen::Vector3d& phi);
/// Jr(phi)^-1: Log(Exp(phi) Exp(d)) ~ phi + Jr^-1(phi) d.
Eigen::Matrix3d rightJacobianInverseSO3(const Eigen::Vector3d& phi);

}  // namespace slamnav::imu
