// A strapdown IMU rigidly mounted on the base: gyro = angular rate of the IMU
// frame, accelerometer = specific force R_w_i^T (a_w - g_w) with g_w = (0,0,-g),
// both with white noise and a bias random walk. Noise densities are the
// continuous-time ones of libs/imu (ImuNoiseParams), discretised per sample:
// sigma_d = sigma_c / sqrt(dt) for white noise, sigma_c * sqrt(dt) per step
// for the random walk (Kalibr / Forster conventions).
#pragma once

#include <random>
#include <string>
#include <vector>

#include "slamnav/config/Field.h"
#include "slamnav/imu/ImuTypes.h"
#include "slamnav/sim3d/Trajectory.h"

namespace slamnav::sim3d {

/// The [imu] section (noise names as libs/imu's [imu_noise]; zero = off).
struct ImuSimParams {
  bool enabled = true;
  std::string label = "IMU";
  double rate_hz = 200;
  double gravity_mps2 = 9.80665;
  double gyro_noise_density = 1.7e-4;      ///< rad/s/sqrt(Hz)
  double accel_noise_density = 2.0e-3;     ///< m/s^2/sqrt(Hz)
  double gyro_bias_random_walk = 2.0e-5;   ///< rad/s^2/sqrt(Hz)
  double accel_bias_random_walk = 3.0e-3;  ///< m/s^3/sqrt(Hz)
  std::vector<double> initial_gyro_bias_radps = {0, 0, 0};
  std::vector<double> initial_accel_bias_mps2 = {0, 0, 0};
  std::vector<double> pose_on_base = {0, 0, 0.3, 0, 0, 0};  ///< x y z (m) roll pitch yaw (deg)

  template <class V>
  void visit(V& v) {
    v.field("enabled", enabled, "simulate the IMU");
    v.field("label", label, "sensorLabel of the observations");
    v.field("rate_hz", rate_hz, "sample rate", config::between(10, 2000));
    v.field("gravity_mps2", gravity_mps2, "local gravity magnitude", config::between(9.7, 9.9));
    v.field("gyro_noise_density", gyro_noise_density, "gyro white noise, rad/s/sqrt(Hz)", config::nonNegative());
    v.field("accel_noise_density", accel_noise_density, "accel white noise, m/s^2/sqrt(Hz)", config::nonNegative());
    v.field("gyro_bias_random_walk", gyro_bias_random_walk, "gyro bias random walk, rad/s^2/sqrt(Hz)",
            config::nonNegative());
    v.field("accel_bias_random_walk", accel_bias_random_walk, "accel bias random walk, m/s^3/sqrt(Hz)",
            config::nonNegative());
    v.field("initial_gyro_bias_radps", initial_gyro_bias_radps, "gyro bias at the start: x y z");
    v.field("initial_accel_bias_mps2", initial_accel_bias_mps2, "accelerometer bias at the start: x y z");
    v.field("pose_on_base", pose_on_base, "IMU pose on the base: x_m y_m z_m roll_deg pitch_deg yaw_deg");
  }
  void validate() const;
};

struct ImuReading {
  imu::ImuSample sample;  ///< stamp_s in seconds since the start
  imu::ImuBias true_bias; ///< the bias inside this sample
};

class ImuSimulator {
 public:
  ImuSimulator(const ImuSimParams& p, std::uint64_t seed);
  /// The next sample (index 0 at t = 0, then every 1/rate_hz); call in order.
  ImuReading next(const Trajectory& traj);
  /// Noise-free reading of the IMU at time t.
  imu::ImuSample ideal(const Trajectory& traj, double t) const;
  std::size_t index() const { return k_; }
  double stampOf(std::size_t k) const { return double(k) / p_.rate_hz; }

 private:
  ImuSimParams p_;
  Eigen::Isometry3d T_base_imu_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> n01_{0.0, 1.0};
  imu::ImuBias bias_;
  std::size_t k_ = 0;
};

}  // namespace slamnav::sim3d
