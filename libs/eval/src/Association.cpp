#include "slamnav/eval/Association.h"

#include <algorithm>
#include <cmath>

namespace slamnav::eval {

std::vector<AssociatedPair> associateByStamp(const Trajectory& est, const Trajectory& gt, double max_dt_s) {
  struct Candidate {
    AssociatedPair pair;
    double dt;
  };
  std::vector<Candidate> candidates;
  for (std::size_t j = 0; j < gt.size(); ++j)
    if (const auto i = est.nearest(gt[j].stamp_s, max_dt_s))
      candidates.push_back({{*i, j}, std::abs(est[*i].stamp_s - gt[j].stamp_s)});
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const Candidate& a, const Candidate& b) { return a.dt < b.dt; });
  std::vector<bool> est_used(est.size(), false);
  std::vector<AssociatedPair> pairs;
  for (const auto& c : candidates) {
    if (est_used[c.pair.est]) continue;
    est_used[c.pair.est] = true;
    pairs.push_back(c.pair);
  }
  std::sort(pairs.begin(), pairs.end(), [](const AssociatedPair& a, const AssociatedPair& b) { return a.gt < b.gt; });
  return pairs;
}

}  // namespace slamnav::eval
