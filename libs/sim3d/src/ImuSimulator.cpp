#include "slamnav/sim3d/ImuSimulator.h"

#include <cmath>

namespace slamnav::sim3d {

void ImuSimParams::validate() const {
  if (pose_on_base.size() != 6) throw config::InvalidParam("pose_on_base", "needs x_m y_m z_m roll_deg pitch_deg yaw_deg");
  if (initial_gyro_bias_radps.size() != 3) throw config::InvalidParam("initial_gyro_bias_radps", "needs x y z");
  if (initial_accel_bias_mps2.size() != 3) throw config::InvalidParam("initial_accel_bias_mps2", "needs x y z");
}

ImuSimulator::ImuSimulator(const ImuSimParams& p, std::uint64_t seed)
    : p_(p), T_base_imu_(poseFromVector(p.pose_on_base)), rng_(seed) {
  bias_.gyro_radps = Eigen::Vector3d(p.initial_gyro_bias_radps.data());
  bias_.accel_mps2 = Eigen::Vector3d(p.initial_accel_bias_mps2.data());
}

imu::ImuSample ImuSimulator::ideal(const Trajectory& traj, double t) const {
  const Kinematics k = traj.kinematics(t, T_base_imu_);
  imu::ImuSample s;
  s.stamp_s = t;
  s.gyro_radps = k.omega_frame_radps;
  s.accel_mps2 = k.T_world_frame.linear().transpose() * (k.a_world_mps2 - imu::gravityVector(p_.gravity_mps2));
  return s;
}

ImuReading ImuSimulator::next(const Trajectory& traj) {
  const double dt = 1.0 / p_.rate_hz;
  auto gauss3 = [&] { return Eigen::Vector3d(n01_(rng_), n01_(rng_), n01_(rng_)); };
  ImuReading r;
  r.sample = ideal(traj, stampOf(k_));
  r.true_bias = bias_;
  r.sample.gyro_radps += bias_.gyro_radps + p_.gyro_noise_density / std::sqrt(dt) * gauss3();
  r.sample.accel_mps2 += bias_.accel_mps2 + p_.accel_noise_density / std::sqrt(dt) * gauss3();
  bias_.gyro_radps += p_.gyro_bias_random_walk * std::sqrt(dt) * gauss3();
  bias_.accel_mps2 += p_.accel_bias_random_walk * std::sqrt(dt) * gauss3();
  ++k_;
  return r;
}

}  // namespace slamnav::sim3d
