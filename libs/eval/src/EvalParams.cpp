#include "slamnav/eval/EvalParams.h"

#include <cmath>

namespace slamnav::eval {

void EvalParams::validate() const {
  for (double k : rpe_steps)
    if (k != std::floor(k)) throw config::InvalidParam("rpe_steps", "steps must be whole numbers");
}

AteParams EvalParams::ate() const {
  return {max_stamp_diff_s, std::size_t(min_associations), alignmentFromString(alignment)};
}

RpeParams EvalParams::rpe() const {
  RpeParams p;
  p.steps.assign(rpe_steps.begin(), rpe_steps.end());
  p.distances_m = rpe_distances_m;
  return p;
}

LookupTolerance EvalParams::relationLookup() const {
  return {relation_exact_stamp_s, relation_max_interpolation_gap_s};
}

}  // namespace slamnav::eval
