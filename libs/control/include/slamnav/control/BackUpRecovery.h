// Drive straight backwards a fixed distance (Nav2 "backup"), refusing to move
// into anything the costmap or the raw scan shows behind the robot.
#pragma once

#include "slamnav/common/Pose2.h"
#include "slamnav/config/Field.h"
#include "slamnav/control/CollisionChecker.h"
#include "slamnav/control/Recovery.h"

namespace slamnav::control {

struct BackUpRecoveryParams {
  double distance_m = 0.3;
  double speed_mps = 0.1;
  double acc_mps2 = 0.8;
  double period_s = 0.1;
  double time_limit_s = 6.0;
  double check_ahead_s = 1.0;

  template <class V>
  void visit(V& v) {
    v.field("distance_m", distance_m, "distance to reverse", config::positive());
    v.field("speed_mps", speed_mps, "reversing speed", config::positive());
    v.field("acc_mps2", acc_mps2, "linear acceleration limit", config::positive());
    v.field("period_s", period_s, "control period", config::positive());
    v.field("time_limit_s", time_limit_s, "give up after", config::positive());
    v.field("check_ahead_s", check_ahead_s, "collision look-ahead of the command", config::positive());
  }
  void validate() const {}
};

class BackUpRecovery {
 public:
  explicit BackUpRecovery(const BackUpRecoveryParams& p = {}) : p_(p) {}
  void start(const common::Pose2& T_map_base, double now_s);
  RecoveryStep step(const common::Pose2& T_map_base, const Velocity2& current, double now_s,
                    const CollisionChecker& checker);

 private:
  BackUpRecoveryParams p_;
  common::Pose2 T_map_start_;
  double start_s_ = 0;
};

}  // namespace slamnav::control
