// Absolute trajectory error (Sturm et al. 2012): associate by stamp, align the
// estimate to the ground truth (by default the best planar rigid transform),
// then the RMSE of the position differences.
#pragma once

#include <string>
#include <vector>

#include "slamnav/common/Pose2.h"
#include "slamnav/eval/Association.h"
#include "slamnav/eval/ErrorStats.h"
#include "slamnav/eval/Trajectory.h"

namespace slamnav::eval {

enum class Alignment {
  Planar,  ///< SE(2): rotation about z + x/y translation (wheeled robots; the default)
  Se3,     ///< SE(3), Umeyama
  Sim3,    ///< SE(3) + scale (monocular), Umeyama
  None     ///< estimate and ground truth already share a frame
};
/// "planar", "se3", "sim3", "none".
Alignment alignmentFromString(const std::string& name);
const char* toString(Alignment a);

struct AteParams {
  double max_dt_s = 0.02;        ///< association tolerance
  std::size_t min_pairs = 3;     ///< fewer associated poses is a failure
  Alignment alignment = Alignment::Planar;
};

enum class AteStatus { Ok, TooFewAssociations, DegenerateAlignment };
const char* toString(AteStatus s);

struct AteResult {
  AteStatus status = AteStatus::Ok;
  Alignment alignment = Alignment::Planar;
  std::size_t est_poses = 0, gt_poses = 0;
  std::vector<AssociatedPair> pairs;     ///< sorted by ground-truth index
  Eigen::Matrix4d S_gt_est = Eigen::Matrix4d::Identity();  ///< alignment applied to the estimate
  double scale = 1.0;                    ///< of S_gt_est (1 unless Sim3)
  common::Pose2 T_gt_est;                ///< planar part of S_gt_est, for reports
  std::vector<double> translation_errors_m;  ///< per pair, after alignment
  std::vector<double> rotation_errors_deg;   ///< per pair, after alignment
  ErrorStats translation_m;
  ErrorStats rotation_deg;               ///< rotation angle of the difference (|yaw| when planar)
  bool ok() const { return status == AteStatus::Ok; }
};

/// The aligned estimate, a position in the ground-truth frame.
Eigen::Vector3d alignedPosition(const AteResult& r, const StampedPose& est);

AteResult computeAte(const Trajectory& est, const Trajectory& gt, const AteParams& params);

}  // namespace slamnav::eval
