// Wheel odometry of the base: forward speed and yaw rate with scale errors,
// a yaw-rate bias and white noise, integrated into a drifting 2D pose.
#pragma once

#include <random>
#include <string>

#include "slamnav/common/Pose2.h"
#include "slamnav/config/Field.h"
#include "slamnav/sim3d/Trajectory.h"

namespace slamnav::sim3d {

/// The [odometry] section.
struct OdometrySimParams {
  bool enabled = true;
  std::string label = "ODOMETRY";
  double rate_hz = 50;
  double speed_scale_error = 0.01;      ///< measured = true * (1 + e)
  double yaw_rate_scale_error = -0.02;
  double yaw_rate_bias_radps = 0.002;
  double speed_noise_mps = 0.02;
  double yaw_rate_noise_radps = 0.005;

  template <class V>
  void visit(V& v) {
    v.field("enabled", enabled, "simulate wheel odometry");
    v.field("label", label, "sensorLabel of the observations");
    v.field("rate_hz", rate_hz, "sample rate", config::between(1, 1000));
    v.field("speed_scale_error", speed_scale_error, "relative speed error (wheel radius)", config::between(-0.5, 0.5));
    v.field("yaw_rate_scale_error", yaw_rate_scale_error, "relative yaw-rate error (track width)",
            config::between(-0.5, 0.5));
    v.field("yaw_rate_bias_radps", yaw_rate_bias_radps, "constant yaw-rate bias");
    v.field("speed_noise_mps", speed_noise_mps, "one-sigma speed noise per sample", config::nonNegative());
    v.field("yaw_rate_noise_radps", yaw_rate_noise_radps, "one-sigma yaw-rate noise per sample", config::nonNegative());
  }
  void validate() const {}
};

struct OdometryReading {
  double stamp_s = 0;
  common::Pose2 pose;        ///< integrated odometry pose (starts at 0,0,0)
  double speed_mps = 0;      ///< measured
  double yaw_rate_radps = 0; ///< measured
};

class OdometrySimulator {
 public:
  OdometrySimulator(const OdometrySimParams& p, std::uint64_t seed);
  OdometryReading next(const Trajectory& traj);
  double stampOf(std::size_t k) const { return double(k) / p_.rate_hz; }
  std::size_t index() const { return k_; }

 private:
  OdometrySimParams p_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> n01_{0.0, 1.0};
  OdometryReading last_;
  std::size_t k_ = 0;
};

}  // namespace slamnav::sim3d
