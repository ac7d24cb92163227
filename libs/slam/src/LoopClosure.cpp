#include "slamnav/slam/LoopClosure.h"

#include <algorithm>
#include <cmath>

#include "slamnav/odometry/MatchTarget.h"
#include "slamnav/odometry/ScanPreprocessor.h"

namespace slamnav::slam {

using common::Pose2;
using odometry::Points2;

void LoopClosureParams::validate() const {}

Points2 buildSubmap(const std::vector<Points2>& kf_points, const std::vector<Pose2>& T_map_kf, std::size_t center,
                    std::size_t half_width, double voxel_m) {
  const std::size_t lo = center > half_width ? center - half_width : 0;
  const std::size_t hi = std::min(kf_points.size() - 1, center + half_width);
  const Pose2 T_center_map = T_map_kf[center].inverse();
  Points2 out;
  for (std::size_t j = lo; j <= hi; ++j) {
    const Pose2 T_center_j = T_center_map * T_map_kf[j];
    for (const auto& p : kf_points[j]) out.push_back(T_center_j * p);
  }
  return odometry::voxelDownsample(out, voxel_m);
}

namespace {
// Starts around the estimate: the estimate itself first, then a 3x3x3 lattice.
std::vector<Pose2> startPoses(const Pose2& guess, const LoopClosureParams& p) {
  std::vector<Pose2> starts{guess};
  const double a = p.search_yaw_deg * M_PI / 180.0;
  for (int ix = -1; ix <= 1; ++ix)
    for (int iy = -1; iy <= 1; ++iy)
      for (int it = -1; it <= 1; ++it) {
        if (ix == 0 && iy == 0 && it == 0) continue;
        if ((p.search_xy_m == 0 && (ix || iy)) || (a == 0 && it)) continue;
        starts.push_back(guess * Pose2(ix * p.search_xy_m, iy * p.search_xy_m, it * a));
      }
  return starts;
}
}  // namespace

LoopDecision verifyLoop(const Points2& current, const odometry::MatchTarget& submap, const Pose2& T_map_cand,
                        const Pose2& T_map_cur, double path_m, const odometry::ScanMatcher& matcher,
                        const LoopClosureParams& p) {
  LoopDecision d;
  const Pose2 guess = T_map_cand.inverse() * T_map_cur;
  odometry::MatchResult best;
  bool have = false;
  for (const Pose2& start : startPoses(guess, p)) {
    const odometry::MatchResult m = matcher.match(current, submap, start, p.max_correspondence_m);
    if (!m.success()) continue;
    const bool better = !have || m.overlap > best.overlap + 0.02 ||
                        (std::abs(m.overlap - best.overlap) <= 0.02 && m.fitness_m < best.fitness_m);
    if (better) best = m, have = true;
  }
  if (!have) {
    d.reason = "no start converged";
    return d;
  }
  const Pose2 corr = guess.inverse() * best.T_target_source;
  d.T_cand_cur = best.T_target_source;
  d.information = best.information;
  d.fitness_m = best.fitness_m;
  d.overlap = best.overlap;
  d.correction_m = std::hypot(corr.x, corr.y);
  d.correction_deg = std::abs(corr.yaw) * 180.0 / M_PI;
  if (best.overlap < p.min_overlap)
    d.reason = "overlap below min_overlap";
  else if (best.fitness_m > p.max_fitness_m)
    d.reason = "fitness above max_fitness_m";
  else if (d.correction_m > p.max_correction_m + p.max_correction_per_m * path_m)
    d.reason = "translation inconsistent with the estimate";
  else if (d.correction_deg > p.max_correction_deg + p.max_correction_per_m_deg * path_m)
    d.reason = "rotation inconsistent with the estimate";
  else if (best.degenerate_dims > 0)
    d.reason = "degenerate match";
  else {
    d.accepted = true;
    d.reason = "accepted";
  }
  return d;
}

}  // namespace slamnav::slam
