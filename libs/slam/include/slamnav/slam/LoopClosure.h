// Loop-closure verification: match the current keyframe's scan against a
// submap of keyframes around the candidate, from several starts around the
// current estimate, and accept only on fitness + overlap + consistency with
// the drift the odometry can have accumulated since the candidate.
#pragma once

#include <Eigen/Core>
#include <string>
#include <utility>
#include <vector>

#include "slamnav/common/Pose2.h"
#include "slamnav/odometry/ScanMatcher.h"
#include "slamnav/slam/SubmapCache.h"

namespace slamnav::slam {

/// Section [loop_closure].
struct LoopClosureParams {
  bool enabled = true;
  std::uint32_t every_keyframes = 3;      ///< search loops from every n-th keyframe (measured: same accuracy, 2-3x faster than every one)
  std::uint32_t submap_half_width = 6;   ///< keyframes on each side of the candidate
  double submap_voxel_m = 0.05;
  double min_overlap = 0.55;
  double max_fitness_m = 0.07;
  double max_correction_m = 0.5;          ///< allowed disagreement with the estimate ...
  double max_correction_per_m = 0.05;     ///< ... growing with the path since the candidate
  double max_correction_deg = 10.0;
  double max_correction_per_m_deg = 0.5;
  bool wide_search = true;                ///< branch-and-bound search ([loop_search]) when ICP from the estimate fails
  double wide_search_min_sigma_m = 0.25;  ///< ... and the pose is this uncertain (else ICP's basin covers it)
  /// > 0: the wide search's linear window grows to this many sqrt(trace) of the current
  /// position covariance (never below [loop_search] linear_window_m, at most
  /// wide_search_max_window_m): after a long excursion the drift can exceed the fixed window.
  double wide_search_sigma_windows = 1.0;
  double wide_search_max_window_m = 6.0;
  double max_correspondence_m = 0.6;
  /// A match degenerate along some direction (a corridor's axis): reject it, or
  /// accept it for the observable directions only (its information along the
  /// degenerate ones removed, so it cannot hold a shortened corridor).
  std::string degenerate_matches = "reject";

  template <class V>
  void visit(V& v);
  void validate() const;
};

struct LoopDecision {
  bool accepted = false;
  std::string reason;              ///< "accepted" or why not
  common::Pose2 T_cand_cur;        ///< matched relative pose
  Eigen::Matrix3d information = Eigen::Matrix3d::Zero();
  double fitness_m = 0, overlap = 0;
  int degenerate_dims = 0;         ///< directions the match could not constrain (information removed there)
  double correction_m = 0, correction_deg = 0;  ///< vs. the estimate before the match
};

/// `information` (x, y, yaw) with nothing left along the first `dims` columns of
/// `basis` (scaled coordinates x, y, yaw * length_m, as the matchers return them).
Eigen::Matrix3d projectOutDegenerate(const Eigen::Matrix3d& information, const Eigen::Matrix3d& basis, int dims,
                                     double length_m);

/// First and last keyframe of the submap around `center` among `count` keyframes.
std::pair<std::size_t, std::size_t> submapWindow(std::size_t center, std::size_t half_width, std::size_t count);

/// Points of keyframes [center − w, center + w] in the frame of `center`.
odometry::Points2 buildSubmap(const std::vector<odometry::Points2>& keyframe_points_base,
                              const std::vector<common::Pose2>& T_map_kf, std::size_t center,
                              std::size_t half_width, double voxel_m);

/// Verify a loop between keyframe `cand` (its submap given) and the current keyframe:
/// ICP from the estimate, then (when that fails and `wide` is given) a
/// branch-and-bound search around it refined by the same ICP.
/// `sigma_m` = sqrt(trace) of the current position covariance.
LoopDecision verifyLoop(const odometry::Points2& current_points_base, Submap& submap,
                        const common::Pose2& T_map_cand, const common::Pose2& T_map_cur, double path_between_m,
                        double sigma_m, const odometry::ScanMatcher& matcher,
                        const odometry::CorrelativeMatcher* wide, const LoopClosureParams& params);

}  // namespace slamnav::slam

#include "slamnav/config/Field.h"

template <class V>
void slamnav::slam::LoopClosureParams::visit(V& v) {
  v.field("enabled", enabled, "search and verify loop closures");
  v.field("every_keyframes", every_keyframes, "search loops from every n-th keyframe", config::between(1, 1000));
  v.field("submap_half_width", submap_half_width, "keyframes on each side of the candidate in its submap",
          config::between(0, 1000));
  v.field("submap_voxel_m", submap_voxel_m, "voxel of the submap", config::positive());
  v.field("min_overlap", min_overlap, "accept: inlier fraction at least", config::between(0, 1));
  v.field("max_fitness_m", max_fitness_m, "accept: inlier RMS at most", config::positive());
  v.field("max_correction_m", max_correction_m, "accept: translation change vs estimate (base)", config::positive());
  v.field("max_correction_per_m", max_correction_per_m, "... plus this per metre of path", config::nonNegative());
  v.field("max_correction_deg", max_correction_deg, "accept: rotation change vs estimate (base)", config::positive());
  v.field("max_correction_per_m_deg", max_correction_per_m_deg, "... plus this per metre of path",
          config::nonNegative());
  v.field("wide_search", wide_search, "branch-and-bound search ([loop_search]) when ICP from the estimate fails");
  v.field("wide_search_min_sigma_m", wide_search_min_sigma_m,
          "... and sqrt(trace of the position covariance) is at least this", config::nonNegative());
  v.field("wide_search_sigma_windows", wide_search_sigma_windows,
          "> 0: the wide search's linear window grows to this many sqrt(trace of the position covariance) (0 = fixed window)",
          config::nonNegative());
  v.field("wide_search_max_window_m", wide_search_max_window_m, "... up to this", config::positive());
  v.field("max_correspondence_m", max_correspondence_m, "pairing distance of the verification match",
          config::positive());
  v.field("degenerate_matches", degenerate_matches,
          "a match degenerate along some direction: reject | project (accepted without information along it)",
          config::Choices{{"reject", "project"}});
}
