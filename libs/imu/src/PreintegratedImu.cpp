#include "slamnav/imu/PreintegratedImu.h"

#include "slamnav/imu/So3.h"

namespace slamnav::imu {

namespace {

// Noise transition of one interval (Forster eqs. 62-63, midpoint variant):
// A maps the error [dphi dv dp] at k to k+1, B maps the discrete noise [eta_g eta_a].
Matrix9d propagateCovariance(const Matrix9d& cov, const Eigen::Matrix3d& dR_step, const Eigen::Matrix3d& dR_half,
                             const Eigen::Matrix3d& R_mid, const Eigen::Vector3d& w, const Eigen::Vector3d& a,
                             double dt, const ImuNoiseParams& noise) {
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  const Eigen::Matrix3d Ra_x = R_mid * skew(a);
  Eigen::Matrix<double, 9, 9> A = Eigen::Matrix<double, 9, 9>::Identity();
  A.block<3, 3>(0, 0) = dR_step.transpose();
  A.block<3, 3>(3, 0) = -Ra_x * dR_half.transpose() * dt;
  A.block<3, 3>(6, 0) = -0.5 * Ra_x * dR_half.transpose() * dt * dt;
  A.block<3, 3>(6, 3) = I * dt;
  Eigen::Matrix<double, 9, 6> B = Eigen::Matrix<double, 9, 6>::Zero();
  const Eigen::Matrix3d Jr_half = rightJacobianSO3(w * (0.5 * dt));
  B.block<3, 3>(0, 0) = rightJacobianSO3(w * dt) * dt;
  B.block<3, 3>(3, 0) = -Ra_x * Jr_half * (0.5 * dt * dt);
  B.block<3, 3>(6, 0) = -Ra_x * Jr_half * (0.25 * dt * dt * dt);
  B.block<3, 3>(3, 3) = R_mid * dt;
  B.block<3, 3>(6, 3) = 0.5 * R_mid * dt * dt;
  Eigen::Matrix<double, 6, 6> Q = Eigen::Matrix<double, 6, 6>::Zero();
  Q.diagonal().head<3>().setConstant(noise.gyro_noise_density * noise.gyro_noise_density / dt);
  Q.diagonal().tail<3>().setConstant(noise.accel_noise_density * noise.accel_noise_density / dt);
  return A * cov * A.transpose() + B * Q * B.transpose();
}

}  // namespace

PreintegratedImu integrateInterval(const PreintegratedImu& pre, const Eigen::Vector3d& gyro_mean_radps,
                                   const Eigen::Vector3d& accel_mean_mps2, double dt_s,
                                   const ImuNoiseParams& noise) {
  const double dt = dt_s;
  const Eigen::Vector3d w = gyro_mean_radps - pre.bias_lin.gyro_radps;
  const Eigen::Vector3d a = accel_mean_mps2 - pre.bias_lin.accel_mps2;
  const Eigen::Matrix3d dR_step = expSO3(w * dt);
  const Eigen::Matrix3d dR_half = expSO3(w * (0.5 * dt));
  const Eigen::Matrix3d R_mid = pre.dR * dR_half;
  const Eigen::Vector3d acc_i = R_mid * a;  // in b_i, gravity-free

  PreintegratedImu out = pre;
  out.dt_s = pre.dt_s + dt;
  out.dR = pre.dR * dR_step;
  out.dv = pre.dv + acc_i * dt;
  out.dp = pre.dp + pre.dv * dt + 0.5 * acc_i * dt * dt;

  // Bias Jacobians (Forster App. B), recursions of the scheme above.
  const Eigen::Matrix3d dRmid_dbg = dR_half.transpose() * pre.dR_dbg - rightJacobianSO3(w * (0.5 * dt)) * (0.5 * dt);
  const Eigen::Matrix3d Ra_x = R_mid * skew(a);
  out.dR_dbg = dR_step.transpose() * pre.dR_dbg - rightJacobianSO3(w * dt) * dt;
  out.dv_dbg = pre.dv_dbg - Ra_x * dRmid_dbg * dt;
  out.dv_dba = pre.dv_dba - R_mid * dt;
  out.dp_dbg = pre.dp_dbg + pre.dv_dbg * dt - 0.5 * Ra_x * dRmid_dbg * dt * dt;
  out.dp_dba = pre.dp_dba + pre.dv_dba * dt - 0.5 * R_mid * dt * dt;

  out.covariance = propagateCovariance(pre.covariance, dR_step, dR_half, R_mid, w, a, dt, noise);
  return out;
}

ImuIncrements correctedIncrements(const PreintegratedImu& pre, const ImuBias& bias) {
  const Eigen::Vector3d dbg = bias.gyro_radps - pre.bias_lin.gyro_radps;
  const Eigen::Vector3d dba = bias.accel_mps2 - pre.bias_lin.accel_mps2;
  ImuIncrements inc;
  inc.dR = pre.dR * expSO3(pre.dR_dbg * dbg);
  inc.dv = pre.dv + pre.dv_dbg * dbg + pre.dv_dba * dba;
  inc.dp = pre.dp + pre.dp_dbg * dbg + pre.dp_dba * dba;
  return inc;
}

NavState predict(const NavState& state_i, const PreintegratedImu& pre, const ImuBias& bias, double gravity_mps2) {
  const ImuIncrements inc = correctedIncrements(pre, bias);
  const Eigen::Vector3d g = gravityVector(gravity_mps2);
  const double dt = pre.dt_s;
  NavState s;
  s.R_w_b = state_i.R_w_b * inc.dR;
  s.v_w_b = state_i.v_w_b + g * dt + state_i.R_w_b * inc.dv;
  s.p_w_b = state_i.p_w_b + state_i.v_w_b * dt + 0.5 * g * dt * dt + state_i.R_w_b * inc.dp;
  return s;
}

}  // namespace slamnav::imu
