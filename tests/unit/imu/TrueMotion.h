// Analytic ground-truth motion for IMU tests: constant body rate, constant
// world acceleration; exact (optionally noisy, biased) IMU samples from it.
#pragma once

#include <random>
#include <vector>

#include <Eigen/Dense>

#include "slamnav/imu/ImuTypes.h"
#include "slamnav/imu/So3.h"

namespace slamnav::imu::test {

struct TrueMotion {
  NavState start;
  Eigen::Vector3d omega_b_radps{0.3, -0.2, 0.5};
  Eigen::Vector3d accel_w_mps2{0.8, -0.4, 0.2};
  double gravity_mps2 = 9.80665;

  TrueMotion() {
    start.R_w_b = expSO3({0.1, -0.2, 0.7});
    start.p_w_b = {1.0, 2.0, 0.5};
    start.v_w_b = {2.0, -1.0, 0.3};
  }

  NavState at(double t) const {
    NavState s;
    s.R_w_b = start.R_w_b * expSO3(omega_b_radps * t);
    s.v_w_b = start.v_w_b + accel_w_mps2 * t;
    s.p_w_b = start.p_w_b + start.v_w_b * t + 0.5 * accel_w_mps2 * t * t;
    return s;
  }

  ImuSample sample(double t, const ImuBias& bias = {}) const {
    const Eigen::Vector3d g = gravityVector(gravity_mps2);
    return {t, omega_b_radps + bias.gyro_radps, at(t).R_w_b.transpose() * (accel_w_mps2 - g) + bias.accel_mps2};
  }

  /// Samples at 0, dt, ..., n*dt; white noise of discrete std density/sqrt(dt) when rng is given.
  std::vector<ImuSample> samples(double dt, int n, const ImuBias& bias = {}, std::mt19937* rng = nullptr,
                                 double gyro_density = 0, double accel_density = 0) const {
    std::vector<ImuSample> out;
    std::normal_distribution<double> N(0.0, 1.0);
    for (int k = 0; k <= n; ++k) {
      ImuSample s = sample(k * dt, bias);
      if (rng) {
        for (int a = 0; a < 3; ++a) {
          s.gyro_radps[a] += gyro_density / std::sqrt(dt) * N(*rng);
          s.accel_mps2[a] += accel_density / std::sqrt(dt) * N(*rng);
        }
      }
      out.push_back(s);
    }
    return out;
  }
};

}  // namespace slamnav::imu::test
