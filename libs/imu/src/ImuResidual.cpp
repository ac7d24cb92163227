#include "slamnav/imu/ImuResidual.h"

#include <Eigen/Cholesky>

#include "slamnav/imu/So3.h"

namespace slamnav::imu {

namespace {

// The three world-frame differences the increments are compared with, in b_i.
struct Deltas {
  Eigen::Vector3d dv_i, dp_i;
};

Deltas measuredInBi(const ImuFactorEnds& x, double dt, const Eigen::Vector3d& g) {
  const Eigen::Matrix3d Rt = x.state_i.R_w_b.transpose();
  return {Rt * (x.state_j.v_w_b - x.state_i.v_w_b - g * dt),
          Rt * (x.state_j.p_w_b - x.state_i.p_w_b - x.state_i.v_w_b * dt - 0.5 * g * dt * dt)};
}

}  // namespace

Vector15d imuResidual(const ImuFactorEnds& x, const PreintegratedImu& pre, double gravity_mps2) {
  const ImuIncrements inc = correctedIncrements(pre, x.bias_i);
  const Deltas d = measuredInBi(x, pre.dt_s, gravityVector(gravity_mps2));
  Vector15d r;
  r.segment<3>(0) = logSO3(inc.dR.transpose() * x.state_i.R_w_b.transpose() * x.state_j.R_w_b);
  r.segment<3>(3) = d.dv_i - inc.dv;
  r.segment<3>(6) = d.dp_i - inc.dp;
  r.segment<3>(9) = x.bias_j.gyro_radps - x.bias_i.gyro_radps;
  r.segment<3>(12) = x.bias_j.accel_mps2 - x.bias_i.accel_mps2;
  return r;
}

ImuLinearization linearizeImuResidual(const ImuFactorEnds& x, const PreintegratedImu& pre, double gravity_mps2) {
  ImuLinearization L;
  L.r = imuResidual(x, pre, gravity_mps2);
  const Deltas d = measuredInBi(x, pre.dt_s, gravityVector(gravity_mps2));
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  const Eigen::Matrix3d Rit = x.state_i.R_w_b.transpose();
  const Eigen::Vector3d rR = L.r.segment<3>(0);
  const Eigen::Matrix3d JrInv = rightJacobianInverseSO3(rR);
  const Eigen::Vector3d dbg = x.bias_i.gyro_radps - pre.bias_lin.gyro_radps;
  const double dt = pre.dt_s;

  // Rows: 0 rR, 3 rv, 6 rp, 9 rbg, 12 rba. State columns: 0 phi, 3 p, 6 v.
  L.J_state_i.block<3, 3>(0, 0) = -JrInv * x.state_j.R_w_b.transpose() * x.state_i.R_w_b;
  L.J_state_i.block<3, 3>(3, 0) = skew(d.dv_i);
  L.J_state_i.block<3, 3>(3, 6) = -Rit;
  L.J_state_i.block<3, 3>(6, 0) = skew(d.dp_i);
  L.J_state_i.block<3, 3>(6, 3) = -Rit;
  L.J_state_i.block<3, 3>(6, 6) = -Rit * dt;

  L.J_state_j.block<3, 3>(0, 0) = JrInv;
  L.J_state_j.block<3, 3>(3, 6) = Rit;
  L.J_state_j.block<3, 3>(6, 3) = Rit;

  // Bias columns: 0 bg, 3 ba (Forster eq. after 45, the bias-correction chain).
  L.J_bias_i.block<3, 3>(0, 0) =
      -JrInv * expSO3(rR).transpose() * rightJacobianSO3(pre.dR_dbg * dbg) * pre.dR_dbg;
  L.J_bias_i.block<3, 3>(3, 0) = -pre.dv_dbg;
  L.J_bias_i.block<3, 3>(3, 3) = -pre.dv_dba;
  L.J_bias_i.block<3, 3>(6, 0) = -pre.dp_dbg;
  L.J_bias_i.block<3, 3>(6, 3) = -pre.dp_dba;
  L.J_bias_i.block<3, 3>(9, 0) = -I;
  L.J_bias_i.block<3, 3>(12, 3) = -I;
  L.J_bias_j.block<3, 3>(9, 0) = I;
  L.J_bias_j.block<3, 3>(12, 3) = I;
  return L;
}

Matrix15d imuInformation(const PreintegratedImu& pre, const ImuNoiseParams& noise) {
  Matrix15d info = Matrix15d::Zero();
  info.topLeftCorner<9, 9>() = pre.covariance.ldlt().solve(Matrix9d::Identity());
  const double dt = pre.dt_s;
  const double qg = noise.gyro_bias_random_walk * noise.gyro_bias_random_walk * dt;
  const double qa = noise.accel_bias_random_walk * noise.accel_bias_random_walk * dt;
  info.block<3, 3>(9, 9) = Eigen::Matrix3d::Identity() / qg;
  info.block<3, 3>(12, 12) = Eigen::Matrix3d::Identity() / qa;
  return info;
}

NavState retract(const NavState& x, const Vector9d& delta) {
  NavState y;
  y.R_w_b = x.R_w_b * expSO3(delta.segment<3>(0));
  y.p_w_b = x.p_w_b + delta.segment<3>(3);
  y.v_w_b = x.v_w_b + delta.segment<3>(6);
  return y;
}

ImuBias retract(const ImuBias& b, const Vector6d& delta) {
  ImuBias y;
  y.gyro_radps = b.gyro_radps + delta.head<3>();
  y.accel_mps2 = b.accel_mps2 + delta.tail<3>();
  return y;
}

}  // namespace slamnav::imu
