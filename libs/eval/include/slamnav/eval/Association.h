// Stamp association between an estimated and a ground-truth trajectory:
// nearest stamp within a tolerance, one-to-one (greedy by time difference, as
// TUM's associate.py does).
#pragma once

#include <cstddef>
#include <vector>

#include "slamnav/eval/Trajectory.h"

namespace slamnav::eval {

struct AssociatedPair {
  std::size_t est = 0;  ///< index into the estimate
  std::size_t gt = 0;   ///< index into the ground truth
};

/// Pairs sorted by ground-truth index; each pose used at most once.
std::vector<AssociatedPair> associateByStamp(const Trajectory& est, const Trajectory& gt, double max_dt_s);

}  // namespace slamnav::eval
