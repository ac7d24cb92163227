#include "slamnav/eval/AbsoluteTrajectoryError.h"

#include <cmath>

#include "slamnav/eval/PlanarAlignment.h"

namespace slamnav::eval {

const char* toString(AteStatus s) {
  switch (s) {
    case AteStatus::Ok: return "ok";
    case AteStatus::TooFewAssociations: return "too few associated poses";
    case AteStatus::DegenerateAlignment: return "degenerate alignment (all estimated positions coincide)";
  }
  return "?";
}

AteResult computeAte(const Trajectory& est, const Trajectory& gt, const AteParams& params) {
  AteResult r;
  r.est_poses = est.size();
  r.gt_poses = gt.size();
  // 1. Associate by stamp.
  r.pairs = associateByStamp(est, gt, params.max_dt_s);
  if (r.pairs.size() < std::max<std::size_t>(params.min_pairs, 2)) {
    r.status = AteStatus::TooFewAssociations;
    return r;
  }
  // 2. Align the estimated positions onto the ground truth.
  std::vector<Eigen::Vector2d> src, dst;
  for (const auto& p : r.pairs) {
    src.push_back(est[p.est].t_world_body.head<2>());
    dst.push_back(gt[p.gt].t_world_body.head<2>());
  }
  const auto T_gt_est = alignPlanar(src, dst);
  if (!T_gt_est) {
    r.status = AteStatus::DegenerateAlignment;
    return r;
  }
  r.T_gt_est = *T_gt_est;
  // 3. Residuals after alignment.
  std::vector<double> rot_deg;
  for (const auto& p : r.pairs) {
    const common::Pose2 aligned = r.T_gt_est * est[p.est].planar();
    const common::Pose2 truth = gt[p.gt].planar();
    r.translation_errors_m.push_back((aligned.translation() - truth.translation()).norm());
    rot_deg.push_back(std::abs(common::wrapAngle(aligned.yaw - truth.yaw)) * 180.0 / M_PI);
  }
  r.translation_m = errorStats(r.translation_errors_m);
  r.rotation_deg = errorStats(rot_deg);
  return r;
}

}  // namespace slamnav::eval
