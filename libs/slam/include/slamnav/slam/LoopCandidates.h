// Loop-closure candidates: earlier keyframes that are spatially close to the
// current one, with the search radius grown by the pose uncertainty (seed 000
// §2.3 uses the marginal covariance trace), and far enough back along the path
// that the match is a real revisit rather than the odometry chain itself.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "slamnav/common/Pose2.h"

namespace slamnav::slam {

/// Section [loop_candidates].
struct LoopCandidateParams {
  double search_radius_m = 4.0;     ///< base radius around the current keyframe
  double sigma_gate = 3.0;          ///< radius grows by sigma_gate · sqrt(trace Σxy)
  double max_search_radius_m = 15.0;
  double min_travel_m = 8.0;        ///< path length between the two keyframes
  std::uint32_t max_candidates = 3;
  std::uint32_t min_index_spacing = 3;  ///< picked candidates at least this many keyframes apart
  std::uint32_t covariance_every_keyframes = 10;  ///< marginal covariance refresh period

  template <class V>
  void visit(V& v);
  void validate() const;
};

struct KeyframeSummary {
  common::Pose2 T_map_kf;
  double path_m = 0;                                     ///< travelled distance at this keyframe
  Eigen::Matrix2d cov_xy = Eigen::Matrix2d::Zero();     ///< marginal position covariance
};

struct LoopCandidate {
  std::size_t keyframe = 0;
  double distance_m = 0;
  double gate_m = 0;  ///< radius it had to fall within
};

/// Candidates for `current` among `keyframes[0..current)`, nearest first.
std::vector<LoopCandidate> findLoopCandidates(const std::vector<KeyframeSummary>& keyframes,
                                              std::size_t current, const LoopCandidateParams& params);

}  // namespace slamnav::slam

#include "slamnav/config/Field.h"

template <class V>
void slamnav::slam::LoopCandidateParams::visit(V& v) {
  v.field("search_radius_m", search_radius_m, "base search radius around the current keyframe", config::positive());
  v.field("sigma_gate", sigma_gate, "radius grows by sigma_gate * sqrt(trace of the xy covariances)", config::nonNegative());
  v.field("max_search_radius_m", max_search_radius_m, "upper bound of the grown radius", config::positive());
  v.field("min_travel_m", min_travel_m, "path length between the keyframes of a loop", config::nonNegative());
  v.field("max_candidates", max_candidates, "candidates verified per keyframe", config::between(1, 50));
  v.field("min_index_spacing", min_index_spacing, "picked candidates at least this many keyframes apart", config::between(1, 1000));
  v.field("covariance_every_keyframes", covariance_every_keyframes,
          "recompute the current keyframe's marginal covariance every this many keyframes", config::between(1, 100000));
}
