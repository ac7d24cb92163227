// Static-start initialisation: from a stationary window of samples, the gyro
// bias (mean rate) and roll/pitch from the mean specific force. Yaw is not
// observable and is set to 0; the accel bias cannot be told from tilt here and
// is left at 0 for the back end to estimate.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "slamnav/config/Field.h"
#include "slamnav/imu/ImuTypes.h"

namespace slamnav::imu {

struct StaticInitParams {
  double min_duration_s = 1.0;               ///< shortest usable stationary window
  double max_gyro_mean_std_radps = 1e-3;     ///< std of the gyro mean above this: bias not converged
  double max_accel_norm_error_mps2 = 0.3;    ///< | |mean accel| - g | above this: not stationary / bad scale
  double max_gyro_std_radps = 0.05;          ///< per-axis rate std above this: the vehicle is moving

  template <class V>
  void visit(V& v) {
    v.field("min_duration_s", min_duration_s, "shortest stationary window", config::positive());
    v.field("max_gyro_mean_std_radps", max_gyro_mean_std_radps, "gyro mean std for a converged bias",
            config::positive());
    v.field("max_accel_norm_error_mps2", max_accel_norm_error_mps2, "tolerated |accel| - g", config::positive());
    v.field("max_gyro_std_radps", max_gyro_std_radps, "rate std above which the vehicle moves", config::positive());
  }
  void validate() const {}
};

enum class StaticInitStatus { Ok, TooShort, Moving, BiasNotConverged, BadGravity };
std::string toString(StaticInitStatus s);

struct StaticInitResult {
  StaticInitStatus status = StaticInitStatus::TooShort;
  Eigen::Vector3d gyro_bias_radps = Eigen::Vector3d::Zero();
  Eigen::Vector3d gyro_mean_std_radps = Eigen::Vector3d::Zero();  ///< std of the mean, per axis
  Eigen::Matrix3d R_w_b = Eigen::Matrix3d::Identity();            ///< roll/pitch, yaw = 0
  double roll_rad = 0.0;
  double pitch_rad = 0.0;
  double accel_norm_mps2 = 0.0;
  double duration_s = 0.0;
};

/// Samples must be in increasing stamp order (as ImuPreintegrator accepts them).
StaticInitResult initializeStatic(const std::vector<ImuSample>& samples, const StaticInitParams& params,
                                  double gravity_mps2);

}  // namespace slamnav::imu
