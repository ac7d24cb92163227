#include "slamnav/slam/TrajectoryAssembler.h"

#include <cassert>
#include <cmath>

namespace slamnav::slam {

using common::Pose2;

void TrajectoryAssembler::addScan(double stamp_s, const Pose2& T_odom_base, bool keyframe) {
  double path = 0;
  if (!scans_.empty()) {
    const Pose2& prev = scans_.back().T_odom_base;
    path = scans_.back().path_m + std::hypot(T_odom_base.x - prev.x, T_odom_base.y - prev.y);
  }
  scans_.push_back({stamp_s, T_odom_base, path});
  if (keyframe) keyframe_scans_.push_back(scans_.size() - 1);
}

const Pose2& TrajectoryAssembler::keyframeOdomPose(std::size_t k) const {
  return scans_.at(keyframe_scans_.at(k)).T_odom_base;
}

std::vector<StampedPose2> TrajectoryAssembler::assemble(const std::vector<Pose2>& T_map_keyframes) const {
  assert(T_map_keyframes.size() == keyframe_scans_.size());
  std::vector<StampedPose2> out;
  out.reserve(scans_.size());
  if (keyframe_scans_.empty()) {
    for (const auto& s : scans_) out.push_back({s.stamp_s, s.T_odom_base});
    return out;
  }
  std::vector<Pose2> correction(keyframe_scans_.size());
  for (std::size_t k = 0; k < keyframe_scans_.size(); ++k)
    correction[k] = T_map_keyframes[k] * scans_[keyframe_scans_[k]].T_odom_base.inverse();

  std::size_t k = 0;  // last keyframe at or before scan i (or 0)
  for (std::size_t i = 0; i < scans_.size(); ++i) {
    while (k + 1 < keyframe_scans_.size() && keyframe_scans_[k + 1] <= i) ++k;
    Pose2 C = correction[k];
    const bool between = keyframe_scans_[k] <= i && k + 1 < keyframe_scans_.size();
    if (between) {
      const double a = scans_[keyframe_scans_[k]].path_m, b = scans_[keyframe_scans_[k + 1]].path_m;
      const std::size_t ia = keyframe_scans_[k], ib = keyframe_scans_[k + 1];
      // Distance along the path when the robot moved, else scan count (rotation in place).
      const double s = b - a > 1e-6 ? (scans_[i].path_m - a) / (b - a)
                                    : static_cast<double>(i - ia) / static_cast<double>(ib - ia);
      C = common::interpolate(correction[k], correction[k + 1], s);
    }
    out.push_back({scans_[i].stamp_s, C * scans_[i].T_odom_base});
  }
  return out;
}

}  // namespace slamnav::slam
