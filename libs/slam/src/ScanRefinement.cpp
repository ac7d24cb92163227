#include "slamnav/slam/ScanRefinement.h"

#include <algorithm>
#include <cmath>

namespace slamnav::slam {

using common::Pose2;

RefinementStats refineScanPoses(std::vector<Pose2>& T_map_scan, const std::vector<odometry::Points2>& scan_points,
                                const std::vector<std::size_t>& scan_keyframe, const std::vector<char>& is_keyframe,
                                const std::vector<odometry::Points2>& kf_points, const std::vector<Pose2>& T_map_kf,
                                SubmapCache& submaps, const odometry::ScanMatcher& matcher,
                                const RefinementParams& p) {
  RefinementStats stats;
  for (std::size_t i = 0; i < T_map_scan.size(); ++i) {
    if (i < is_keyframe.size() && is_keyframe[i]) {
      ++(is_keyframe[i] == 2 ? stats.skipped : stats.keyframes);
      continue;
    }
    // The nearest keyframe on the stride: within stride/2 of the scan's own, whose
    // points its submap (half width >= stride/2) still contains.
    const std::size_t own = scan_keyframe[i], stride = std::max<std::size_t>(1, p.submap_stride);
    const std::size_t k = std::min(((own + stride / 2) / stride) * stride, T_map_kf.size() - 1);
    const auto submap = submaps.get(kf_points, T_map_kf, k);
    const Pose2 guess = T_map_kf[k].inverse() * T_map_scan[i];
    const odometry::MatchResult m = matcher.match(scan_points[i], *submap->target, guess, p.max_correspondence_m);
    const Pose2 corr = guess.inverse() * m.T_target_source;
    const bool partial_ok = p.degeneracy_min_support > 0 && m.degenerate_dims < 3;
    const bool good = m.success() && (m.degenerate_dims == 0 || partial_ok) && m.overlap >= p.min_overlap &&
                      m.fitness_m <= p.max_fitness_m && std::hypot(corr.x, corr.y) <= p.max_correction_m &&
                      std::abs(corr.yaw) * 180.0 / M_PI <= p.max_correction_deg;
    if (good) {
      T_map_scan[i] = T_map_kf[k] * m.T_target_source;
      ++stats.refined;
    } else {
      ++stats.kept;
    }
  }
  return stats;
}

}  // namespace slamnav::slam
