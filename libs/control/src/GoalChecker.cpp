#include "slamnav/control/GoalChecker.h"

#include <cmath>

namespace slamnav::control {

double GoalChecker::yawError(const common::Pose2& T_map_base, const common::Pose2& T_map_goal) {
  return common::wrapAngle(T_map_goal.yaw - T_map_base.yaw);
}

GoalState GoalChecker::update(const common::Pose2& T_map_base, const common::Pose2& T_map_goal) {
  const double d = (T_map_goal.translation() - T_map_base.translation()).norm();
  if (d <= p_.xy_tolerance_m) xy_latched_ = true;
  else if (d > p_.xy_tolerance_m + p_.unlatch_margin_m) xy_latched_ = false;
  if (!xy_latched_) return GoalState::Approaching;
  const double yaw_tol = p_.yaw_tolerance_deg * M_PI / 180.0;
  return std::abs(yawError(T_map_base, T_map_goal)) <= yaw_tol ? GoalState::Reached : GoalState::RotatingToGoalYaw;
}

}  // namespace slamnav::control
