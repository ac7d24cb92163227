// Value types shared by the IMU cores: one sample, a bias estimate and the
// navigation state (body frame b in world frame w, z up, gravity (0,0,-g)).
#pragma once

#include <Eigen/Core>

namespace slamnav::imu {

struct ImuSample {
  double stamp_s = 0.0;
  Eigen::Vector3d gyro_radps = Eigen::Vector3d::Zero();   ///< angular rate of b in b
  Eigen::Vector3d accel_mps2 = Eigen::Vector3d::Zero();   ///< specific force in b (reads +g up at rest)
};

struct ImuBias {
  Eigen::Vector3d gyro_radps = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_mps2 = Eigen::Vector3d::Zero();
};

struct NavState {
  Eigen::Matrix3d R_w_b = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p_w_b = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_w_b = Eigen::Vector3d::Zero();
};

/// World gravity vector for a z-up world: (0, 0, -gravity_mps2).
inline Eigen::Vector3d gravityVector(double gravity_mps2) { return {0.0, 0.0, -gravity_mps2}; }

}  // namespace slamnav::imu
