#include "slamnav/control/ProgressChecker.h"

namespace slamnav::control {

bool ProgressChecker::update(const common::Pose2& T_map_base, double now_s) {
  if (!started_ || (T_map_base.translation() - T_map_baseline_.translation()).norm() >= p_.required_movement_m) {
    started_ = true, T_map_baseline_ = T_map_base, baseline_s_ = now_s;
    return true;
  }
  return now_s - baseline_s_ <= p_.time_allowance_s;
}

}  // namespace slamnav::control
