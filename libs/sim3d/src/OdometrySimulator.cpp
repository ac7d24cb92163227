#include "slamnav/sim3d/OdometrySimulator.h"

#include <cmath>

namespace slamnav::sim3d {

OdometrySimulator::OdometrySimulator(const OdometrySimParams& p, std::uint64_t seed) : p_(p), rng_(seed) {}

OdometryReading OdometrySimulator::next(const Trajectory& traj) {
  const double t = stampOf(k_);
  const double v = traj.speed(t), w = traj.yawRate(t);
  const bool moving = std::abs(v) > 1e-6;  // wheels at rest read exactly zero
  OdometryReading r;
  r.stamp_s = t;
  r.speed_mps = moving ? v * (1 + p_.speed_scale_error) + p_.speed_noise_mps * n01_(rng_) : 0.0;
  r.yaw_rate_radps =
      moving ? w * (1 + p_.yaw_rate_scale_error) + p_.yaw_rate_bias_radps + p_.yaw_rate_noise_radps * n01_(rng_) : 0.0;
  if (k_ == 0) {
    r.pose = common::Pose2(0, 0, 0);
  } else {  // midpoint integration of the mean measured rates over the interval
    const double dt = t - last_.stamp_s;
    const double vm = 0.5 * (r.speed_mps + last_.speed_mps), wm = 0.5 * (r.yaw_rate_radps + last_.yaw_rate_radps);
    const double th = last_.pose.yaw + 0.5 * wm * dt;
    r.pose = common::Pose2(last_.pose.x + vm * dt * std::cos(th), last_.pose.y + vm * dt * std::sin(th),
                           last_.pose.yaw + wm * dt);
  }
  last_ = r;
  ++k_;
  return r;
}

}  // namespace slamnav::sim3d
