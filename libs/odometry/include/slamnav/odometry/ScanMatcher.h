// The scan-matcher strategy: align a source scan to a MatchTarget from an
// initial guess. One factory picks the implementation from [matcher] method.
#pragma once

#include <memory>
#include <string>

#include "slamnav/odometry/MatchResult.h"
#include "slamnav/odometry/MatchTarget.h"
#include "slamnav/odometry/MatcherParams.h"

namespace slamnav::odometry {

class ScanMatcher {
 public:
  virtual ~ScanMatcher() = default;
  /// `source` in its own frame; `guess` = T_target_source to start from;
  /// `max_correspondence_m` > 0 overrides the configured pairing distance
  /// (the odometry passes its adaptive threshold).
  virtual MatchResult match(const Points2& source, const MatchTarget& target, const common::Pose2& guess,
                            double max_correspondence_m = 0.0) const = 0;
  virtual std::string name() const = 0;
};

/// Throws std::invalid_argument for an unknown method (the config layer already restricts it).
std::unique_ptr<ScanMatcher> makeScanMatcher(const MatcherParams& params);

/// Quality of an alignment, measured the same way for every matcher.
struct AlignmentQuality {
  double fitness_m = 0.0;
  double overlap = 0.0;
  std::size_t inliers = 0;
  Eigen::Matrix3d information = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();
  int degenerate_dims = 0;
  Eigen::Matrix3d degenerate_basis = Eigen::Matrix3d::Zero();
  /// Localizability (when degeneracy_min_support > 0): supporting pairs along the
  /// weakest translation axis, the strongest one and the rotation; the weakest axis.
  Eigen::Vector3d localizability = Eigen::Vector3d::Zero();
  Eigen::Vector2d weak_axis = Eigen::Vector2d::Zero();
};

/// Pairs every source point (moved by T) with its nearest target point within
/// inlier_distance_m; information = point-to-line Hessian / residual variance.
AlignmentQuality evaluateAlignment(const Points2& source, const MatchTarget& target,
                                   const common::Pose2& T_target_source, const MatcherParams& params);

}  // namespace slamnav::odometry
