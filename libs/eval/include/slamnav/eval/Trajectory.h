// A time-stamped trajectory of SE(3) poses T_world_body (planar ones have z = 0
// and a yaw-only quaternion), sorted by stamp, with look-up by stamp.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "slamnav/common/Pose2.h"

namespace slamnav::eval {

struct StampedPose {
  double stamp_s = 0;
  Eigen::Vector3d t_world_body = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_world_body = Eigen::Quaterniond::Identity();

  /// Projection on the plane: x, y and the yaw of the rotation.
  common::Pose2 planar() const;
  static StampedPose fromPlanar(double stamp_s, const common::Pose2& T_world_body);
};

/// How a pose is looked up at an arbitrary stamp.
struct LookupTolerance {
  double exact_s = 1e-4;            ///< a pose this close in time is taken as is
  double max_interpolation_gap_s = 1.0;  ///< interpolate only between poses this close
};

class Trajectory {
 public:
  Trajectory() = default;
  /// `poses` must be sorted by strictly increasing stamp (asserted).
  explicit Trajectory(std::vector<StampedPose> poses);

  /// Append a pose whose stamp is later than the last one (asserted).
  void append(const StampedPose& p);
  void appendPlanar(double stamp_s, const common::Pose2& T_world_body);

  std::size_t size() const { return poses_.size(); }
  bool empty() const { return poses_.empty(); }
  const StampedPose& operator[](std::size_t i) const { return poses_[i]; }
  const std::vector<StampedPose>& poses() const { return poses_; }

  /// Index of the pose nearest to `stamp_s` if within `max_dt_s`.
  std::optional<std::size_t> nearest(double stamp_s, double max_dt_s) const;

  /// Planar pose at `stamp_s`: an exact stamp match, or SE(2) interpolation
  /// between the two bracketing poses; nullopt when outside or over a gap.
  std::optional<common::Pose2> planarAt(double stamp_s, const LookupTolerance& tol) const;

  /// Path length of the planar positions, metres.
  double planarLength() const;

 private:
  std::vector<StampedPose> poses_;
};

}  // namespace slamnav::eval
