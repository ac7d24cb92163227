// Relative pose error (Sturm et al. 2012; Geiger et al. 2012 for distances):
// the error of the motion between two associated poses a fixed number of
// steps, or a fixed travelled ground-truth distance, apart, in SE(3) (planar
// trajectories give |yaw| errors). No alignment needed.
#pragma once

#include <string>
#include <vector>

#include "slamnav/eval/Association.h"
#include "slamnav/eval/ErrorStats.h"
#include "slamnav/eval/Trajectory.h"

namespace slamnav::eval {

struct RpeParams {
  std::vector<int> steps = {1, 10};                  ///< in associated poses
  std::vector<double> distances_m = {1.0, 5.0, 10.0};  ///< along the ground truth
};

struct RpeResult {
  enum class Unit { Steps, Metres } unit = Unit::Steps;
  double delta = 1;             ///< steps or metres
  ErrorStats translation_m;     ///< |t| of inv(gt delta) * est delta
  ErrorStats rotation_deg;
  ErrorStats translation_pct;   ///< distances only: |t| / travelled distance * 100 (KITTI style)
  std::string label() const;    ///< "1 step", "10 steps", "5 m"
};

/// One result per requested step and distance (count 0 when too short).
std::vector<RpeResult> computeRpe(const Trajectory& est, const Trajectory& gt,
                                  const std::vector<AssociatedPair>& pairs, const RpeParams& params);

}  // namespace slamnav::eval
