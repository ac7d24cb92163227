// Spin in place by a fixed angle (Nav2 "spin"), stopping on the way if the
// footprint would touch something (matters for polygon footprints).
#pragma once

#include "slamnav/common/Pose2.h"
#include "slamnav/config/Field.h"
#include "slamnav/control/CollisionChecker.h"
#include "slamnav/control/Recovery.h"
#include "slamnav/control/RotateInPlace.h"

namespace slamnav::control {

struct RotateRecoveryParams {
  double angle_deg = 90.0;  ///< signed: positive turns left
  double tolerance_deg = 3.0;
  double time_limit_s = 10.0;
  double check_ahead_s = 0.5;
  RotateParams rotate;

  template <class V>
  void visit(V& v) {
    v.field("angle_deg", angle_deg, "signed angle to spin");
    v.field("tolerance_deg", tolerance_deg, "done within this", config::positive());
    v.field("time_limit_s", time_limit_s, "give up after", config::positive());
    v.field("check_ahead_s", check_ahead_s, "collision look-ahead of the command", config::positive());
    v.field("max_w_radps", rotate.max_w_radps, "highest yaw rate", config::positive());
    v.field("acc_w_radps2", rotate.acc_w_radps2, "yaw acceleration limit", config::positive());
  }
  void validate() const { rotate.validate(); }
};

class RotateRecovery {
 public:
  explicit RotateRecovery(const RotateRecoveryParams& p = {}) : p_(p) {}
  void start(const common::Pose2& T_map_base, double now_s);
  RecoveryStep step(const common::Pose2& T_map_base, const Velocity2& current, double now_s,
                    const CollisionChecker& checker);

 private:
  RotateRecoveryParams p_;
  double start_s_ = 0, turned_rad_ = 0, last_yaw_ = 0;
};

}  // namespace slamnav::control
