#include "slamnav/slam/LoopClosure.h"

#include <algorithm>
#include <cmath>

#include "slamnav/odometry/CorrelativeMatcher.h"
#include "slamnav/odometry/MatchTarget.h"
#include "slamnav/odometry/ScanPreprocessor.h"

namespace slamnav::slam {

using common::Pose2;
using odometry::Points2;

void LoopClosureParams::validate() const {}

std::pair<std::size_t, std::size_t> submapWindow(std::size_t center, std::size_t half_width, std::size_t count) {
  return {center > half_width ? center - half_width : 0, std::min(count - 1, center + half_width)};
}

Points2 buildSubmap(const std::vector<Points2>& kf_points, const std::vector<Pose2>& T_map_kf, std::size_t center,
                    std::size_t half_width, double voxel_m) {
  const auto [lo, hi] = submapWindow(center, half_width, kf_points.size());
  const Pose2 T_center_map = T_map_kf[center].inverse();
  Points2 out;
  for (std::size_t j = lo; j <= hi; ++j) {
    const Pose2 T_center_j = T_center_map * T_map_kf[j];
    const Eigen::Matrix2d R = T_center_j.rotation();
    const Eigen::Vector2d t = T_center_j.translation();
    for (const auto& p : kf_points[j]) out.push_back(R * p + t);
  }
  return odometry::voxelDownsample(out, voxel_m);
}


namespace {
// Gates of one converged match: overlap, fitness, consistency with the drift
// the path since the candidate can explain, and a well-constrained solution.
LoopDecision judge(const odometry::MatchResult& m, const Pose2& guess, double path_m, const LoopClosureParams& p) {
  LoopDecision d;
  const Pose2 corr = guess.inverse() * m.T_target_source;
  d.T_cand_cur = m.T_target_source;
  d.information = m.information;
  d.fitness_m = m.fitness_m;
  d.overlap = m.overlap;
  d.correction_m = std::hypot(corr.x, corr.y);
  d.correction_deg = std::abs(corr.yaw) * 180.0 / M_PI;
  if (m.overlap < p.min_overlap)
    d.reason = "overlap below min_overlap";
  else if (m.fitness_m > p.max_fitness_m)
    d.reason = "fitness above max_fitness_m";
  else if (d.correction_m > p.max_correction_m + p.max_correction_per_m * path_m)
    d.reason = "translation inconsistent with the estimate";
  else if (d.correction_deg > p.max_correction_deg + p.max_correction_per_m_deg * path_m)
    d.reason = "rotation inconsistent with the estimate";
  else if (m.degenerate_dims > 0)
    d.reason = "degenerate match";
  else
    d.accepted = true, d.reason = "accepted";
  return d;
}
}  // namespace

LoopDecision verifyLoop(const Points2& current, Submap& submap, const Pose2& T_map_cand, const Pose2& T_map_cur,
                        double path_m, double sigma_m, const odometry::ScanMatcher& matcher,
                        const odometry::CorrelativeMatcher* wide, const LoopClosureParams& p) {
  if (sigma_m < p.wide_search_min_sigma_m) wide = nullptr;
  const Pose2 guess = T_map_cand.inverse() * T_map_cur;
  LoopDecision best;
  best.reason = "no start converged";
  const odometry::MatchResult direct = matcher.match(current, *submap.target, guess, p.max_correspondence_m);
  if (direct.success()) {
    best = judge(direct, guess, path_m, p);
    if (best.accepted || !wide) return best;
  }
  if (!wide) return best;
  const odometry::WideSearchResult found = wide->search(current, submap.gridFor(*wide), guess);
  if (!found.found) {
    if (!direct.success()) best.reason = "wide search found no pose";
    return best;
  }
  const odometry::MatchResult refined =
      matcher.match(current, *submap.target, found.T_target_source, p.max_correspondence_m);
  if (!refined.success()) return best;
  LoopDecision d = judge(refined, guess, path_m, p);
  if (d.accepted || !direct.success()) d.reason = d.accepted ? "accepted (wide search)" : d.reason + " (wide search)";
  return d.accepted || !direct.success() ? d : best;
}

}  // namespace slamnav::slam
