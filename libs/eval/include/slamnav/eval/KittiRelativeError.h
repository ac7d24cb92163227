// KITTI odometry metric (Geiger et al., CVPR 2012, devkit evaluate_odometry):
// for every first pose (every `step` poses) and every segment length L, the
// pose a path length L further along the ground truth; the translational error
// of the relative motion over that segment, |t(inv(dGT) * dEST)| / L, and its
// rotation angle / L, averaged over all segments. In SE(3): no alignment needed.
#pragma once

#include <vector>

#include "slamnav/eval/Trajectory.h"

namespace slamnav::eval {

struct KittiParams {
  std::vector<double> lengths_m = {100, 200, 300, 400, 500, 600, 700, 800};
  std::size_t step = 10;   ///< first poses every `step` associated poses (the devkit's 10 frames)
  double max_dt_s = 0.02;  ///< estimate <-> ground truth association by stamp
};

struct KittiSegmentError {
  double length_m = 0;
  double translation_pct = 0;    ///< mean over its segments
  double rotation_deg_per_m = 0;
  std::size_t segments = 0;
};

struct KittiResult {
  std::vector<KittiSegmentError> per_length;  ///< only lengths with at least one segment
  double translation_pct = 0;     ///< mean over all segments (the devkit's number)
  double rotation_deg_per_m = 0;
  std::size_t segments = 0;       ///< 0: the trajectory is shorter than every length
  std::size_t associated = 0;
};

KittiResult computeKittiError(const Trajectory& est, const Trajectory& gt, const KittiParams& p = {});

}  // namespace slamnav::eval
