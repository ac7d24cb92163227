// Rotate and back-up recoveries.
#include <algorithm>
#include <cmath>

#include "slamnav/control/BackUpRecovery.h"
#include "slamnav/control/RotateRecovery.h"

namespace slamnav::control {

std::string toString(RecoveryStatus s) {
  switch (s) {
    case RecoveryStatus::Running: return "running";
    case RecoveryStatus::Succeeded: return "succeeded";
    case RecoveryStatus::Blocked: return "blocked";
    case RecoveryStatus::TimedOut: return "timed out";
  }
  return "?";
}

namespace {
bool motionCollides(const common::Pose2& T, const Velocity2& cmd, double horizon_s, const CollisionChecker& checker) {
  return checker.firstCollision(rollout(T, cmd, horizon_s, 0.05)) >= 0;
}
}  // namespace

void RotateRecovery::start(const common::Pose2& T_map_base, double now_s) {
  start_s_ = now_s, turned_rad_ = 0, last_yaw_ = T_map_base.yaw;
}

RecoveryStep RotateRecovery::step(const common::Pose2& T_map_base, const Velocity2& current, double now_s,
                                  const CollisionChecker& checker) {
  turned_rad_ += common::wrapAngle(T_map_base.yaw - last_yaw_);
  last_yaw_ = T_map_base.yaw;
  const double remaining = p_.angle_deg * M_PI / 180.0 - turned_rad_;
  if (std::abs(remaining) <= p_.tolerance_deg * M_PI / 180.0) return {RecoveryStatus::Succeeded, {}};
  if (now_s - start_s_ > p_.time_limit_s) return {RecoveryStatus::TimedOut, {}};
  const Velocity2 cmd = rotateTowards(remaining, current, p_.rotate);
  if (motionCollides(T_map_base, cmd, p_.check_ahead_s, checker)) return {RecoveryStatus::Blocked, {}};
  return {RecoveryStatus::Running, cmd};
}

void BackUpRecovery::start(const common::Pose2& T_map_base, double now_s) {
  T_map_start_ = T_map_base, start_s_ = now_s;
}

RecoveryStep BackUpRecovery::step(const common::Pose2& T_map_base, const Velocity2& current, double now_s,
                                  const CollisionChecker& checker) {
  const double travelled = (T_map_base.translation() - T_map_start_.translation()).norm();
  if (travelled >= p_.distance_m) return {RecoveryStatus::Succeeded, {}};
  if (now_s - start_s_ > p_.time_limit_s) return {RecoveryStatus::TimedOut, {}};
  // Slow down for the last stretch so the base stops on the distance.
  const double remaining = p_.distance_m - travelled;
  const double target = -std::min(p_.speed_mps, std::sqrt(2.0 * p_.acc_mps2 * remaining));
  const double dv = p_.acc_mps2 * p_.period_s;
  const Velocity2 cmd{std::clamp(target, current.v_mps - dv, current.v_mps + dv), 0.0};
  const Velocity2 probe{-p_.speed_mps, 0.0};  // check the full reversing speed, not the ramp
  if (motionCollides(T_map_base, probe, p_.check_ahead_s, checker)) return {RecoveryStatus::Blocked, {}};
  return {RecoveryStatus::Running, cmd};
}

}  // namespace slamnav::control
