#include "slamnav/navigation/GlobalRelocalizer.h"

#include <algorithm>
#include <cmath>

#include "slamnav/navigation/MatchConfidence.h"
#include "slamnav/odometry/CorrelativeMatcher.h"
#include "slamnav/odometry/IcpMatcher.h"

namespace slamnav::navigation {

std::string toString(RelocalizationStatus s) {
  switch (s) {
    case RelocalizationStatus::Success: return "success";
    case RelocalizationStatus::TooFewPoints: return "too few scan points";
    case RelocalizationStatus::NoCandidate: return "no candidate pose on free space";
    case RelocalizationStatus::VerificationFailed: return "no candidate confirmed by ICP";
    case RelocalizationStatus::Ambiguous: return "ambiguous (a distant pose matches as well)";
  }
  return "?";
}

namespace {

odometry::MatcherParams refineParams(const LocalizerParams& p) {
  odometry::MatcherParams m;
  m.method = "icp_point_to_line";
  m.max_iterations = p.max_iterations;
  m.max_correspondence_m = std::max(p.max_correspondence_m, 2 * p.reloc_resolution_m);
  m.inlier_distance_m = p.inlier_distance_m;
  m.max_correction_m = 4 * p.reloc_resolution_m + 0.5;
  m.max_correction_deg = 20;
  m.min_overlap = 0.0;  // judged by the confidence instead
  m.max_fitness_m = 10 * p.fitness_scale_m;
  return m;
}

struct TileBest {
  common::Pose2 T;
  double score = 0;
};

}  // namespace

RelocalizationResult relocalize(const odometry::Points2& scan, const LocalizationMap& map, const LocalizerParams& p) {
  RelocalizationResult out;
  if (scan.size() < 10) return out.status = RelocalizationStatus::TooFewPoints, out;
  // 1. Every tile of the free space, every heading sector: its best pose; a
  //    tile keeps its reloc_per_tile best distinct ones (the true pose is often
  //    the runner-up of its tile: a symmetric room, a wall seen from both sides).
  odometry::WideSearchParams w;
  w.linear_window_m = 0.5 * p.reloc_tile_m;
  const int sectors = std::max(1, p.reloc_heading_sectors);
  w.angular_window_deg = 180.0 / sectors;
  w.resolution_m = p.reloc_resolution_m * p.reloc_heading_step_cells;  // sets the heading step only
  w.sigma_m = p.reloc_sigma_m;
  w.levels = p.reloc_levels;
  w.min_score = p.reloc_min_score;
  const odometry::MatcherParams refine = refineParams(p);
  const odometry::CorrelativeMatcher search(w, refine);
  const odometry::LikelihoodGrid& grid = map.likelihood();
  std::vector<TileBest> best;
  const Eigen::Vector2d lo = map.freeMin(), hi = map.freeMax();
  const auto distinct = [&](const TileBest& a, const TileBest& b) {
    return (a.T.translation() - b.T.translation()).norm() >= 0.5 * p.reloc_ambiguity_m ||
           std::abs(common::wrapAngle(a.T.yaw - b.T.yaw)) >= 30 * M_PI / 180;
  };
  for (double y = lo.y() + 0.5 * p.reloc_tile_m; y < hi.y() + 0.5 * p.reloc_tile_m; y += p.reloc_tile_m)
    for (double x = lo.x() + 0.5 * p.reloc_tile_m; x < hi.x() + 0.5 * p.reloc_tile_m; x += p.reloc_tile_m) {
      ++out.tiles;
      std::vector<TileBest> tile;
      for (int k = 0; k < sectors; ++k) {
        const double yaw = sectors == 1 ? 0.0 : -M_PI + (k + 0.5) * 2 * M_PI / sectors;
        const odometry::WideSearchResult r = search.search(scan, grid, common::Pose2(x, y, yaw));
        out.nodes += r.nodes;
        if (r.found && map.isFree(r.T_target_source.translation())) tile.push_back({r.T_target_source, r.score});
      }
      std::sort(tile.begin(), tile.end(), [](const TileBest& a, const TileBest& b) { return a.score > b.score; });
      std::vector<TileBest> kept;
      for (const TileBest& t : tile)
        if (static_cast<int>(kept.size()) < p.reloc_per_tile &&
            std::all_of(kept.begin(), kept.end(), [&](const TileBest& k) { return distinct(t, k); }))
          kept.push_back(t);
      best.insert(best.end(), kept.begin(), kept.end());
    }
  if (best.empty()) return out.status = RelocalizationStatus::NoCandidate, out;
  // 2. The best tiles refined by ICP and scored like tracking.
  std::sort(best.begin(), best.end(), [](const TileBest& a, const TileBest& b) { return a.score > b.score; });
  best.resize(std::min(best.size(), std::size_t(p.reloc_hypotheses)));
  const odometry::IcpMatcher icp(refine, /*point_to_line=*/true);
  // No prediction: a weak prior of position_std_scale_m and 5 deg.
  const Eigen::Matrix3d prior =
      Eigen::Vector3d(std::pow(p.position_std_scale_m, 2), std::pow(p.position_std_scale_m, 2), std::pow(5 * M_PI / 180, 2))
          .asDiagonal();
  std::vector<std::pair<RelocalizationHypothesis, Eigen::Matrix3d>> verified;
  for (const TileBest& b : best) {
    const odometry::MatchResult m = icp.match(scan, map.target(), b.T);
    if (!m.success() || !map.isFree(m.T_target_source.translation())) continue;
    RelocalizationHypothesis h{m.T_target_source, b.score, matchFitQuality(m, p), matchConfidence(m, p, prior)};
    // Two tiles that found the same place: keep the better one.
    const auto same = std::find_if(verified.begin(), verified.end(), [&](const auto& v) {
      return (v.first.T_map_base.translation() - h.T_map_base.translation()).norm() < p.reloc_ambiguity_m;
    });
    if (same == verified.end()) verified.emplace_back(h, posteriorCovariance(m, prior));
    else if (h.fit_quality > same->first.fit_quality) *same = {h, posteriorCovariance(m, prior)};
  }
  std::sort(verified.begin(), verified.end(),
            [](const auto& a, const auto& b) { return a.first.fit_quality > b.first.fit_quality; });
  for (const auto& v : verified) out.hypotheses.push_back(v.first);
  if (verified.empty() || verified.front().first.fit_quality < p.reloc_min_confidence)
    return out.status = RelocalizationStatus::VerificationFailed, out;
  out.T_map_base = verified.front().first.T_map_base;
  out.confidence = verified.front().first.confidence;
  out.covariance = verified.front().second;
  // 3. A distant rival almost as good: the scan cannot tell the places apart.
  if (verified.size() > 1 && verified[1].first.fit_quality > verified[0].first.fit_quality - p.reloc_min_margin)
    return out.status = RelocalizationStatus::Ambiguous, out;
  out.status = RelocalizationStatus::Success;
  return out;
}

}  // namespace slamnav::navigation
