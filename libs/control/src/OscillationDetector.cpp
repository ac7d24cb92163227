#include "slamnav/control/OscillationDetector.h"

#include <cmath>

namespace slamnav::control {

namespace {
int signOf(double x, double dead) { return x > dead ? 1 : (x < -dead ? -1 : 0); }
}  // namespace

void OscillationDetector::reset() {
  last_w_sign_ = last_v_sign_ = 0;
  flip_stamps_.clear();
  oscillating_ = false;
}

bool OscillationDetector::update(double stamp_s, const Velocity2& cmd, const common::Pose2& T_map_base) {
  const int ws = signOf(cmd.w_radps, p_.min_w_radps), vs = signOf(cmd.v_mps, p_.min_v_mps);
  if ((ws && last_w_sign_ && ws != last_w_sign_) || (vs && last_v_sign_ && vs != last_v_sign_))
    flip_stamps_.push_back(stamp_s);
  if (ws) last_w_sign_ = ws;
  if (vs) last_v_sign_ = vs;
  while (!flip_stamps_.empty() && stamp_s - flip_stamps_.front() > p_.window_s) flip_stamps_.pop_front();

  if (!oscillating_ && static_cast<int>(flip_stamps_.size()) >= p_.flips_to_trigger) {
    oscillating_ = true;
    T_map_flagged_ = T_map_base;
    yaw_travelled_ = 0, last_yaw_ = T_map_base.yaw;
  } else if (oscillating_) {
    yaw_travelled_ += common::wrapAngle(T_map_base.yaw - last_yaw_);  // net: wiggling does not count
    last_yaw_ = T_map_base.yaw;
    const double moved = (T_map_base.translation() - T_map_flagged_.translation()).norm();
    if (moved >= p_.clear_distance_m || std::abs(yaw_travelled_) >= p_.clear_angle_deg * M_PI / 180.0) {
      oscillating_ = false;
      flip_stamps_.clear();
    }
  }
  return oscillating_;
}

}  // namespace slamnav::control
