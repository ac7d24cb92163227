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


Eigen::Matrix3d projectOutDegenerate(const Eigen::Matrix3d& information, const Eigen::Matrix3d& basis, int dims,
                                     double length_m) {
  if (dims <= 0) return information;
  // Scaled coordinates u = D d, D = diag(1, 1, L): the information of u is D^-1 I D^-1.
  const Eigen::Matrix3d Dinv = Eigen::Vector3d(1.0, 1.0, 1.0 / std::max(length_m, 1e-3)).asDiagonal();
  Eigen::Matrix3d P = Eigen::Matrix3d::Identity();
  for (int i = 0; i < dims; ++i) P -= basis.col(i) * basis.col(i).transpose();
  const Eigen::Matrix3d Iu = Dinv * information * Dinv;
  const Eigen::Matrix3d D = Eigen::Vector3d(1.0, 1.0, std::max(length_m, 1e-3)).asDiagonal();
  return D * (P * Iu * P) * D;
}

namespace {
double rmsRadius(const Points2& pts) {
  if (pts.empty()) return 1.0;
  double s = 0;
  for (const auto& p : pts) s += p.squaredNorm();
  return std::sqrt(s / double(pts.size()));
}

// Gates of one converged match: overlap, fitness, consistency with the drift
// the path since the candidate can explain, and a well-constrained solution.
LoopDecision judge(const odometry::MatchResult& m, const Pose2& guess, double path_m, double length_m,
                   const LoopClosureParams& p) {
  LoopDecision d;
  d.degenerate_dims = m.degenerate_dims;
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
  else if (m.degenerate_dims > 0 && (p.degenerate_matches != "project" || m.degenerate_dims >= 3))
    d.reason = "degenerate match";
  else if (m.degenerate_dims > 0)
    d.accepted = true, d.reason = "accepted (observable directions)",
    d.information = projectOutDegenerate(m.information, m.degenerate_basis, m.degenerate_dims, length_m);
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
    best = judge(direct, guess, path_m, rmsRadius(current), p);
    if (best.accepted || !wide) return best;
  }
  if (!wide) return best;
  // The window grows with the uncertainty (the submap's grid stays the one of
  // the configured window; shifted points beyond it score 0).
  const double window_m = std::min(p.wide_search_max_window_m, p.wide_search_sigma_windows * sigma_m);
  const odometry::WideSearchResult found = wide->search(current, submap.gridFor(*wide), guess,
                                                        std::max(window_m, wide->params().linear_window_m));
  if (!found.found) {
    if (!direct.success()) best.reason = "wide search found no pose";
    return best;
  }
  const odometry::MatchResult refined =
      matcher.match(current, *submap.target, found.T_target_source, p.max_correspondence_m);
  if (!refined.success()) return best;
  LoopDecision d = judge(refined, guess, path_m, rmsRadius(current), p);
  if (d.accepted || !direct.success()) d.reason = d.accepted ? "accepted (wide search)" : d.reason + " (wide search)";
  return d.accepted || !direct.success() ? d : best;
}

}  // namespace slamnav::slam
