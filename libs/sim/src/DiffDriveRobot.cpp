#include "slamnav/sim/DiffDriveRobot.h"

#include <algorithm>
#include <cmath>

namespace slamnav::sim {
namespace {
constexpr double kDeg = M_PI / 180.0;

double approach(double current, double target, double max_delta) {
  return current + std::clamp(target - current, -max_delta, max_delta);
}
}  // namespace

common::Pose2 integrateArc(const common::Pose2& T_a_b, double v_mps, double w_radps, double dt_s) {
  const double dyaw = w_radps * dt_s;
  double dx, dy;
  if (std::abs(dyaw) < 1e-9) {
    dx = v_mps * dt_s;
    dy = 0;
  } else {
    const double r = v_mps / w_radps;
    dx = r * std::sin(dyaw);
    dy = r * (1 - std::cos(dyaw));
  }
  return T_a_b * common::Pose2(dx, dy, dyaw);
}

DiffDriveRobot::DiffDriveRobot(const DiffDriveLimits& limits, const OdometryNoiseParams& noise,
                               const common::Pose2& T_world_base)
    : limits_(limits), noise_(noise), T_world_base_(T_world_base), T_odom_base_(T_world_base), rng_(noise.seed) {}

void DiffDriveRobot::command(double v_mps, double w_radps) {
  const double w_max = limits_.max_w_degps * kDeg;
  cmd_v_ = std::isfinite(v_mps) ? std::clamp(v_mps, -limits_.max_v_mps, limits_.max_v_mps) : 0.0;
  cmd_w_ = std::isfinite(w_radps) ? std::clamp(w_radps, -w_max, w_max) : 0.0;
}

void DiffDriveRobot::step(double dt_s) {
  // 1. Velocities move toward the command under the acceleration limits.
  v_ = approach(v_, cmd_v_, limits_.max_acc_mps2 * dt_s);
  w_ = approach(w_, cmd_w_, limits_.max_acc_degps2 * kDeg * dt_s);
  // 2. Ground truth follows the exact arc.
  const common::Pose2 T_prev_next = between(T_world_base_, integrateArc(T_world_base_, v_, w_, dt_s));
  T_world_base_ = T_world_base_ * T_prev_next;
  const double dist = std::abs(v_) * dt_s, turn = std::abs(w_) * dt_s;
  distance_m_ += dist;
  // 3. Odometry measures the same increment with noise and bias.
  std::normal_distribution<double> n01(0.0, 1.0);
  const double sxy = noise_.xy_std_per_m * dist;
  const double syaw = noise_.yaw_std_deg_per_m * kDeg * dist + noise_.yaw_std_per_rad * turn;
  const common::Pose2 measured(T_prev_next.x + sxy * n01(rng_), T_prev_next.y + sxy * n01(rng_),
                               T_prev_next.yaw * (1 + noise_.yaw_bias_per_rad) + syaw * n01(rng_));
  T_odom_base_ = T_odom_base_ * measured;
}

}  // namespace slamnav::sim
