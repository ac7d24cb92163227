// Decides when a scan becomes a keyframe: by distance (fixed, or growing with
// speed as clamp(gain * speed, min, max)), by turned angle, or by elapsed time.
// INI section [keyframes] for SLAM nodes; the odometry's local map uses its own copy.
#pragma once

#include <optional>
#include <string>

#include "slamnav/common/Pose2.h"
#include "slamnav/config/Field.h"

namespace slamnav::odometry {

struct KeyframeParams {
  double min_distance_m = 0.5;   ///< distance threshold (the lower clamp when speed-adaptive)
  double min_angle_deg = 15.0;
  double max_interval_s = 0.0;   ///< 0 = no time rule
  bool speed_adaptive = false;   ///< distance = clamp(speed_gain_s * speed, min_distance_m, max_distance_m)
  double speed_gain_s = 0.5;
  double max_distance_m = 5.0;

  template <class V>
  void visit(V& v) {
    v.field("min_distance_m", min_distance_m, "keyframe every this distance", config::nonNegative());
    v.field("min_angle_deg", min_angle_deg, "... or this turn", config::nonNegative());
    v.field("max_interval_s", max_interval_s, "... or this time (0 = off)", config::nonNegative());
    v.field("speed_adaptive", speed_adaptive, "distance grows with speed");
    v.field("speed_gain_s", speed_gain_s, "adaptive distance per m/s", config::positive());
    v.field("max_distance_m", max_distance_m, "adaptive distance upper clamp", config::positive());
  }
  void validate() const {
    if (speed_adaptive && max_distance_m < min_distance_m)
      throw config::InvalidParam("max_distance_m", "must be >= min_distance_m");
  }
};

enum class KeyframeReason { None, First, Distance, Angle, Time };
std::string toString(KeyframeReason r);

class KeyframeSelector {
 public:
  explicit KeyframeSelector(const KeyframeParams& params) : params_(params) {}

  /// Distance threshold in force at `speed_mps`.
  double distanceThreshold(double speed_mps) const;
  /// Why `T_odom_base` at `stamp_s` would be a keyframe (None if it would not). Pure.
  KeyframeReason check(const common::Pose2& T_odom_base, double stamp_s, double speed_mps) const;
  /// check(), and remember the pose as the last keyframe when it is one.
  KeyframeReason update(const common::Pose2& T_odom_base, double stamp_s, double speed_mps);
  void reset() { last_.reset(); }

 private:
  struct Last {
    common::Pose2 T_odom_base;
    double stamp_s;
  };
  KeyframeParams params_;
  std::optional<Last> last_;
};

}  // namespace slamnav::odometry
