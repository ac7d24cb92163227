// A pose for every input scan, not only for keyframes: each scan keeps its
// front-end (odometry-frame) pose, and the map correction of the keyframes
// around it (T_map_kf · T_odom_kf⁻¹) is interpolated by travelled distance.
// After loop closure the whole trajectory bends smoothly with the keyframes.
#pragma once

#include <cstddef>
#include <vector>

#include "slamnav/common/Pose2.h"

namespace slamnav::slam {

struct StampedPose2 {
  double stamp_s = 0;
  common::Pose2 pose;
};

class TrajectoryAssembler {
 public:
  /// Record a scan's front-end pose; `keyframe` is true when the scan became a keyframe.
  void addScan(double stamp_s, const common::Pose2& T_odom_base, bool keyframe);

  std::size_t scanCount() const { return scans_.size(); }
  std::size_t keyframeCount() const { return keyframe_scans_.size(); }
  /// Front-end pose of keyframe k.
  const common::Pose2& keyframeOdomPose(std::size_t k) const;

  /// Every scan in the map frame, given the optimised pose of every keyframe
  /// (same order as the keyframes were added). Scans before the first keyframe
  /// take its correction, scans after the last keyframe take the last one's.
  std::vector<StampedPose2> assemble(const std::vector<common::Pose2>& T_map_keyframes) const;

 private:
  struct Scan {
    double stamp_s;
    common::Pose2 T_odom_base;
    double path_m;  ///< travelled distance along the front-end trajectory
  };
  std::vector<Scan> scans_;
  std::vector<std::size_t> keyframe_scans_;  ///< scan index of each keyframe
};

}  // namespace slamnav::slam
