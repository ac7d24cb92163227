#include "slamnav/slam3d/ImuVelocityFilter.h"

#include <Eigen/Dense>
#include <algorithm>

namespace slamnav::slam3d {

void ImuVelocityFilter::reset(const Eigen::Vector3d& position_m, const Eigen::Vector3d& velocity_mps,
                              double velocity_sigma_mps) {
  active_ = true;
  p_m_ = position_m;
  v_mps_ = velocity_mps;
  P_.setZero();
  P_.topLeftCorner<3, 3>() = Eigen::Matrix3d::Identity() * (p_.position_sigma_m * p_.position_sigma_m);
  P_.bottomRightCorner<3, 3>() = Eigen::Matrix3d::Identity() * (velocity_sigma_mps * velocity_sigma_mps);
}

Eigen::Vector3d ImuVelocityFilter::predict(const Eigen::Matrix3d& R0, const imu::PreintegratedImu& pre,
                                           const Eigen::Vector3d& g_odom, double accel_noise_density) {
  const double dt = pre.dt_s;
  // Forster eq. 33 (world frame = odometry frame): p1 = p0 + v0 dt + g dt^2/2 + R0 dp, v1 = v0 + g dt + R0 dv.
  p_m_ += v_mps_ * dt + 0.5 * g_odom * dt * dt + R0 * pre.dp;
  v_mps_ += g_odom * dt + R0 * pre.dv;
  Eigen::Matrix<double, 6, 6> F = Eigen::Matrix<double, 6, 6>::Identity();
  F.topRightCorner<3, 3>() = Eigen::Matrix3d::Identity() * dt;
  // White acceleration of density q: the standard integrated random-walk process noise.
  const double q = accel_noise_density * accel_noise_density + p_.unmodelled_accel_density * p_.unmodelled_accel_density;
  Eigen::Matrix<double, 6, 6> Q;
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  Q << I * (q * dt * dt * dt / 3.0), I * (q * dt * dt / 2.0), I * (q * dt * dt / 2.0), I * (q * dt);
  P_ = F * P_ * F.transpose() + Q;
  return p_m_;
}

void ImuVelocityFilter::correct(const Eigen::Vector3d& position_m, const Eigen::Matrix3Xd& unobserved,
                                const Eigen::Matrix3d& covariance) {
  correctWithCovariance(position_m, unobserved,
                        covariance + Eigen::Matrix3d::Identity() * (p_.position_sigma_m * p_.position_sigma_m));
}

void ImuVelocityFilter::correctWithCovariance(const Eigen::Vector3d& position_m, const Eigen::Matrix3Xd& unobserved,
                                              const Eigen::Matrix3d& covariance) {
  // Measured directions: the orthogonal complement of `unobserved`.
  Eigen::Matrix3d measured = Eigen::Matrix3d::Identity();
  if (unobserved.cols() > 0) {
    const Eigen::JacobiSVD<Eigen::Matrix3Xd> svd(unobserved, Eigen::ComputeFullU);
    const double smax = svd.singularValues()(0);
    int rank = 0;
    for (Eigen::Index i = 0; i < svd.singularValues().size(); ++i)
      if (svd.singularValues()(i) > 1e-6 * std::max(smax, 1e-12)) ++rank;
    const Eigen::Matrix3d U = svd.matrixU();
    measured = U.rightCols(3 - rank) * U.rightCols(3 - rank).transpose();
    if (rank >= 3) return;
  }
  // z = M p (M the projector on the measured subspace): with H = [M 0] and R = sigma^2 M plus a
  // tiny regulariser off it, the update leaves the unmeasured directions as predicted.
  Eigen::Matrix<double, 3, 6> H = Eigen::Matrix<double, 3, 6>::Zero();
  H.leftCols<3>() = measured;
  const Eigen::Matrix3d Rm = measured * covariance * measured + 1e6 * (Eigen::Matrix3d::Identity() - measured);
  const Eigen::Matrix3d S = H * P_ * H.transpose() + Rm;
  const Eigen::Matrix<double, 6, 3> K = P_ * H.transpose() * S.inverse();
  Eigen::Matrix<double, 6, 1> x;
  x << p_m_, v_mps_;
  x += K * (measured * (position_m - p_m_));
  p_m_ = x.head<3>();
  v_mps_ = x.tail<3>();
  const Eigen::Matrix<double, 6, 6> IKH = Eigen::Matrix<double, 6, 6>::Identity() - K * H;
  P_ = IKH * P_ * IKH.transpose() + K * Rm * K.transpose();  // Joseph form
  P_ = 0.5 * (P_ + P_.transpose());
}

}  // namespace slamnav::slam3d
