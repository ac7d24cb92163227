// Edge-by-edge replay of a pose graph through an online back end, as a SLAM
// front end would feed it: per-update wall times and the final χ².
#pragma once

#include <string>
#include <vector>

#include "slamnav/backend/IncrementalOptimizer.h"
#include "slamnav/backend/PoseGraph.h"

namespace slamnav::bench {

struct ReplayStats {
  std::string contender;
  std::size_t updates = 0, solves = 0;
  std::vector<double> update_s;  ///< wall time of each update (add + update)
  double total_s = 0, chi2 = 0;
  double eliminated = 0, back_substituted = 0;  ///< summed over solving updates (partial factorisation)
  std::vector<double> columns;   ///< per update: block columns re-eliminated (0 when no solve)
  std::vector<char> solved;      ///< per update: a linear solve happened
  std::vector<int> span;         ///< per update: newest − oldest pose index of its edge (loop span)
  bool finished = true;          ///< false: stopped at the time cap
  backend::UpdateTiming timing;  ///< summed over the updates (partial factorisations)
  double cliques = 0;            ///< cliques re-eliminated, summed
  double mean_ms() const;
  double percentile_ms(double p) const;
  double max_ms() const;
  /// Mean over the updates in [from, to) fractions of the replay (e.g. 0, 0.2).
  double bucket_mean_ms(double from, double to) const;
  /// Over the solving updates in [from, to): mean columns re-eliminated and mean loop span.
  double bucket_columns(double from, double to) const;
  double bucket_span(double from, double to) const;
};

/// One update() per edge, edges ordered by their newest variable (as a front end adds them),
/// variables added just before their first edge, the first one fixed.
ReplayStats replayIncremental(const backend::PoseGraph& g, const backend::IncrementalParams& params,
                              const std::string& label, double cap_s);
/// Odometry leaves placed by composition, a batch LM re-solve from the current estimate every
/// `every` updates and after the last one.
ReplayStats replayBatchEvery(const backend::PoseGraph& g, int every, double cap_s);

}  // namespace slamnav::bench
