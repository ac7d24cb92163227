// "Is the robot getting anywhere?" (Nav2's SimpleProgressChecker): stuck when
// it has not left a required_movement_m circle within time_allowance_s. DWA
// can sit still with legal rollouts in a local minimum; this is what tells
// the navigator to recover and replan.
#pragma once

#include "slamnav/common/Pose2.h"
#include "slamnav/config/Field.h"

namespace slamnav::control {

struct ProgressCheckerParams {
  double required_movement_m = 0.5;
  double time_allowance_s = 10.0;

  template <class V>
  void visit(V& v) {
    v.field("required_movement_m", required_movement_m, "travel that counts as progress", config::positive());
    v.field("time_allowance_s", time_allowance_s, "time allowed to make that progress", config::positive());
  }
  void validate() const {}
};

class ProgressChecker {
 public:
  explicit ProgressChecker(const ProgressCheckerParams& p = {}) : p_(p) {}
  /// False once the robot is stuck (until it moves or reset()).
  bool update(const common::Pose2& T_map_base, double now_s);
  void reset() { started_ = false; }

 private:
  ProgressCheckerParams p_;
  bool started_ = false;
  common::Pose2 T_map_baseline_;
  double baseline_s_ = 0;
};

}  // namespace slamnav::control
