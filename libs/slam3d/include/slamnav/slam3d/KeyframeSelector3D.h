// Keyframe decision of the 3D pipeline: a new keyframe after distance_m of
// translation, angle_deg of rotation or max_interval_s since the last one; with
// speed_adaptive the distance grows with speed (seed 000: adaptive keyframe
// distance), clamped to [distance_m, adaptive_max_m]. Pure.
#pragma once

#include <Eigen/Geometry>
#include <optional>

#include "slamnav/slam3d/Lio3DParams.h"

namespace slamnav::slam3d {

class KeyframeSelector3D {
 public:
  explicit KeyframeSelector3D(const Keyframe3DParams& p) : p_(p) {}
  /// True when the pose at stamp_s starts a keyframe (the first one always
  /// does); the decision is remembered as the new reference.
  bool decide(double stamp_s, const Eigen::Isometry3d& T_odom_base, double speed_mps);
  /// The distance a keyframe needs at this speed.
  double distanceThreshold(double speed_mps) const;

 private:
  Keyframe3DParams p_;
  std::optional<Eigen::Isometry3d> last_;
  double last_stamp_s_ = 0;
};

}  // namespace slamnav::slam3d
