// Goal arrival with xy/yaw tolerances and a latch: once within xy tolerance
// the position counts as reached (the robot then turns in place to the goal
// yaw) until it drifts beyond xy tolerance + unlatch margin.
#pragma once

#include "slamnav/common/Pose2.h"
#include "slamnav/config/Field.h"

namespace slamnav::control {

struct GoalCheckerParams {
  double xy_tolerance_m = 0.25;
  double yaw_tolerance_deg = 10.0;
  double unlatch_margin_m = 0.15;

  template <class V>
  void visit(V& v) {
    v.field("xy_tolerance_m", xy_tolerance_m, "position tolerance", config::positive());
    v.field("yaw_tolerance_deg", yaw_tolerance_deg, "heading tolerance", config::between(0, 180));
    v.field("unlatch_margin_m", unlatch_margin_m, "extra drift before the xy latch releases", config::nonNegative());
  }
  void validate() const {}
};

enum class GoalState { Approaching, RotatingToGoalYaw, Reached };

class GoalChecker {
 public:
  explicit GoalChecker(const GoalCheckerParams& p = {}) : p_(p) {}
  GoalState update(const common::Pose2& T_map_base, const common::Pose2& T_map_goal);
  void reset() { xy_latched_ = false; }
  /// Heading error goal - robot, wrapped to (-pi, pi].
  static double yawError(const common::Pose2& T_map_base, const common::Pose2& T_map_goal);

 private:
  GoalCheckerParams p_;
  bool xy_latched_ = false;
};

}  // namespace slamnav::control
