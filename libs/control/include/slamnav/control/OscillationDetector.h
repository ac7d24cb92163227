// Oscillation detection with hysteresis: the yaw-rate command (or the forward
// speed) changing sign flips_to_trigger times within window_s while the robot
// stays put raises the flag; it drops only once the robot has travelled
// clear_distance_m (or turned clear_angle_deg) since it rose.
#pragma once

#include <deque>

#include "slamnav/common/Pose2.h"
#include "slamnav/config/Field.h"
#include "slamnav/control/Trajectory.h"

namespace slamnav::control {

struct OscillationParams {
  double window_s = 4.0;
  int flips_to_trigger = 3;
  double min_w_radps = 0.05;      ///< smaller yaw rates have no sign
  double min_v_mps = 0.02;        ///< smaller speeds have no sign
  double clear_distance_m = 0.3;
  double clear_angle_deg = 90.0;

  template <class V>
  void visit(V& v) {
    v.field("window_s", window_s, "time window counting sign flips", config::positive());
    v.field("flips_to_trigger", flips_to_trigger, "sign flips that raise the flag", config::between(1, 100));
    v.field("min_w_radps", min_w_radps, "yaw rates below this have no sign", config::nonNegative());
    v.field("min_v_mps", min_v_mps, "speeds below this have no sign", config::nonNegative());
    v.field("clear_distance_m", clear_distance_m, "travel that clears the flag", config::positive());
    v.field("clear_angle_deg", clear_angle_deg, "rotation that clears the flag", config::positive());
  }
  void validate() const {}
};

class OscillationDetector {
 public:
  explicit OscillationDetector(const OscillationParams& p = {}) : p_(p) {}
  /// Feed the command sent at stamp_s from pose T_map_base; returns oscillating().
  bool update(double stamp_s, const Velocity2& cmd, const common::Pose2& T_map_base);
  bool oscillating() const { return oscillating_; }
  void reset();

 private:
  OscillationParams p_;
  int last_w_sign_ = 0, last_v_sign_ = 0;
  std::deque<double> flip_stamps_;
  bool oscillating_ = false;
  common::Pose2 T_map_flagged_;
  double yaw_travelled_ = 0, last_yaw_ = 0;
};

}  // namespace slamnav::control
