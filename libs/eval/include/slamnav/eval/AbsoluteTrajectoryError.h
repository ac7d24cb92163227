// Absolute trajectory error (Sturm et al. 2012): associate by stamp, align the
// estimate to the ground truth with the best planar rigid transform, then the
// RMSE of the position differences.
#pragma once

#include <string>
#include <vector>

#include "slamnav/common/Pose2.h"
#include "slamnav/eval/Association.h"
#include "slamnav/eval/ErrorStats.h"
#include "slamnav/eval/Trajectory.h"

namespace slamnav::eval {

struct AteParams {
  double max_dt_s = 0.02;        ///< association tolerance
  std::size_t min_pairs = 3;     ///< fewer associated poses is a failure
};

enum class AteStatus { Ok, TooFewAssociations, DegenerateAlignment };
const char* toString(AteStatus s);

struct AteResult {
  AteStatus status = AteStatus::Ok;
  std::size_t est_poses = 0, gt_poses = 0;
  std::vector<AssociatedPair> pairs;     ///< sorted by ground-truth index
  common::Pose2 T_gt_est;                ///< alignment applied to the estimate
  std::vector<double> translation_errors_m;  ///< per pair, after alignment
  ErrorStats translation_m;
  ErrorStats rotation_deg;               ///< |yaw difference| after alignment
  bool ok() const { return status == AteStatus::Ok; }
};

AteResult computeAte(const Trajectory& est, const Trajectory& gt, const AteParams& params);

}  // namespace slamnav::eval
