#include "slamnav/slam/LoopCandidates.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace slamnav::slam {

void LoopCandidateParams::validate() const {
  if (max_search_radius_m < search_radius_m)
    throw config::InvalidParam("max_search_radius_m", "must be >= search_radius_m");
}

std::vector<LoopCandidate> findLoopCandidates(const std::vector<KeyframeSummary>& keyframes,
                                              std::size_t current, const LoopCandidateParams& p) {
  std::vector<LoopCandidate> all;
  if (current >= keyframes.size()) return all;
  const KeyframeSummary& cur = keyframes[current];
  for (std::size_t j = 0; j < current; ++j) {
    const KeyframeSummary& kf = keyframes[j];
    if (cur.path_m - kf.path_m < p.min_travel_m) continue;
    // Both poses are uncertain; the sum of marginals bounds their relative uncertainty.
    const double sigma = std::sqrt(std::max(0.0, (cur.cov_xy + kf.cov_xy).trace()));
    const double gate = std::min(p.max_search_radius_m, p.search_radius_m + p.sigma_gate * sigma);
    const double d = std::hypot(cur.T_map_kf.x - kf.T_map_kf.x, cur.T_map_kf.y - kf.T_map_kf.y);
    if (d <= gate) all.push_back({j, d, gate});
  }
  std::sort(all.begin(), all.end(),
            [](const LoopCandidate& a, const LoopCandidate& b) { return a.distance_m < b.distance_m; });
  std::vector<LoopCandidate> picked;
  for (const auto& c : all) {
    if (picked.size() >= p.max_candidates) break;
    const bool near_picked = std::any_of(picked.begin(), picked.end(), [&](const LoopCandidate& q) {
      return static_cast<std::size_t>(std::llabs(static_cast<long long>(q.keyframe) -
                                                 static_cast<long long>(c.keyframe))) < p.min_index_spacing;
    });
    if (!near_picked) picked.push_back(c);
  }
  return picked;
}

}  // namespace slamnav::slam
