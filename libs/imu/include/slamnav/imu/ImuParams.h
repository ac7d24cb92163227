// IMU parameters read from INI: the noise model ([imu_noise]) and the
// preintegration limits and local gravity ([imu]).
#pragma once

#include "slamnav/config/Field.h"

namespace slamnav::imu {

/// Continuous-time noise densities (datasheet / Allan variance values).
struct ImuNoiseParams {
  double gyro_noise_density = 1.7e-4;   ///< rad/s/sqrt(Hz), white noise on the rate
  double accel_noise_density = 2.0e-3;  ///< m/s^2/sqrt(Hz), white noise on the specific force
  double gyro_bias_random_walk = 2.0e-5;   ///< rad/s^2/sqrt(Hz)
  double accel_bias_random_walk = 3.0e-3;  ///< m/s^3/sqrt(Hz)

  template <class V>
  void visit(V& v) {
    v.field("gyro_noise_density", gyro_noise_density, "gyro white noise, rad/s/sqrt(Hz)", config::positive());
    v.field("accel_noise_density", accel_noise_density, "accel white noise, m/s^2/sqrt(Hz)", config::positive());
    v.field("gyro_bias_random_walk", gyro_bias_random_walk, "gyro bias random walk, rad/s^2/sqrt(Hz)",
            config::positive());
    v.field("accel_bias_random_walk", accel_bias_random_walk, "accel bias random walk, m/s^3/sqrt(Hz)",
            config::positive());
  }
  void validate() const {}
};

struct ImuParams {
  double gravity_mps2 = 9.80665;  ///< local gravity magnitude (e.g. 9.798 in Nanjing)
  double max_sample_gap_s = 0.05; ///< a larger gap between samples is a returned problem

  template <class V>
  void visit(V& v) {
    v.field("gravity_mps2", gravity_mps2, "local gravity magnitude", config::between(9.7, 9.9));
    v.field("max_sample_gap_s", max_sample_gap_s, "largest accepted gap between IMU samples", config::positive());
  }
  void validate() const {}
};

}  // namespace slamnav::imu
