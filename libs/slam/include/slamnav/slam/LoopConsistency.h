// Pairwise consistency of loop closures (after PCM, Mangelson et al. 2018): two
// loops between nearby keyframes close a cycle through the estimate's short
// chains between their ends; a loop the graph disagrees with is removed only
// when its own neighbours disagree with it too — so a group of mutually
// consistent loops that fight an over-confident odometry chain (a corridor
// measured short) survives, and a lone wrong loop among good ones does not.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "slamnav/common/Pose2.h"

namespace slamnav::slam {

/// A loop edge as it sits in the graph: T_from_to measured, its information in the
/// residual's coordinates (translation in `from`'s frame, yaw).
struct LoopEdge2 {
  std::size_t from = 0, to = 0;
  common::Pose2 T_from_to;
  Eigen::Matrix3d information = Eigen::Matrix3d::Identity();
};

/// χ² of the cycle L ⊖ (T_{L.from, M.from} ⊕ M ⊕ T_{M.to, L.to}), the chains taken from the
/// estimate `T_map_kf`; covariance = both loops' (M's propagated into L's frame), chains exact.
double pairwiseCycleChi2(const LoopEdge2& L, const LoopEdge2& M, const std::vector<common::Pose2>& T_map_kf);

struct LoopSupport {
  int consistent = 0, inconsistent = 0;  ///< neighbours whose cycle with the loop is within / beyond the bound
};

/// Neighbours of `L` = loops in `others` whose both ends lie within `window_kf` keyframes of L's
/// (L itself, i.e. identical ends and measurement, is skipped); each is counted by its cycle χ².
LoopSupport loopSupport(const LoopEdge2& L, const std::vector<LoopEdge2>& others,
                        const std::vector<common::Pose2>& T_map_kf, std::size_t window_kf, double max_cycle_chi2);

/// The rule: remove a loop over the graph's χ² bound only when some neighbour disagrees with it
/// and no more neighbours agree than disagree (a loop nobody can check is left to the kernel).
inline bool graphRejects(const LoopSupport& s) { return s.inconsistent > 0 && s.consistent <= s.inconsistent; }

}  // namespace slamnav::slam
