// X-ICP-style localizability of a 2D alignment (Tuna et al., "X-ICP:
// Localizability-aware LiDAR registration", T-RO 2024), the 2D version of what
// libs/odometry3d does for point-to-plane: per principal translation direction
// of sum(n n^T) over the point-to-line pairs, the number of pairs whose normal
// is aligned with it by at least `alignment`; for the rotation, the pairs whose
// normalised moment |p x n| / |p| reaches it. Fewer than `min_support` pairs =
// degenerate. Unlike an eigenvalue ratio of the Hessian, noise-tilted normals on
// corridor walls (|n . axis| ~ 0.05) never count, and the many wall pairs do not
// inflate the scale the weak direction is compared with.
#pragma once

#include <Eigen/Core>

#include "slamnav/common/Pose2.h"
#include "slamnav/odometry/MatchTarget.h"

namespace slamnav::odometry {

struct Localizability2D {
  /// Principal translation directions (unit, source frame), weakest first.
  Eigen::Matrix2d axes = Eigen::Matrix2d::Identity();
  /// Supporting pairs: translation along axes.col(0), along axes.col(1), rotation.
  Eigen::Vector3d support = Eigen::Vector3d::Zero();
  std::size_t line_pairs = 0;
  int degenerate_dims = 0;
  /// First degenerate_dims columns: the degenerate directions in the matcher's
  /// scaled coordinates (x, y, yaw * rms radius), as ObservableStep returns them.
  Eigen::Matrix3d basis = Eigen::Matrix3d::Zero();
};

/// Pairs every source point (moved by T_target_source) with its nearest target
/// point within max_distance_m; only target points with a normal count.
Localizability2D localizability2D(const Points2& source, const MatchTarget& target,
                                  const common::Pose2& T_target_source, double max_distance_m, double alignment,
                                  double min_support);

}  // namespace slamnav::odometry
