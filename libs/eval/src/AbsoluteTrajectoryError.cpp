#include "slamnav/eval/AbsoluteTrajectoryError.h"

#include <cassert>
#include <cmath>

#include "slamnav/eval/PlanarAlignment.h"
#include "slamnav/eval/SpatialAlignment.h"

namespace slamnav::eval {

const char* toString(AteStatus s) {
  switch (s) {
    case AteStatus::Ok: return "ok";
    case AteStatus::TooFewAssociations: return "too few associated poses";
    case AteStatus::DegenerateAlignment: return "degenerate alignment (all estimated positions coincide)";
  }
  return "?";
}

Alignment alignmentFromString(const std::string& name) {
  if (name == "se3") return Alignment::Se3;
  if (name == "sim3") return Alignment::Sim3;
  if (name == "none") return Alignment::None;
  assert(name == "planar");  // config::Choices guarantee the spelling
  return Alignment::Planar;
}

const char* toString(Alignment a) {
  switch (a) {
    case Alignment::Planar: return "planar";
    case Alignment::Se3: return "se3";
    case Alignment::Sim3: return "sim3";
    case Alignment::None: return "none";
  }
  return "?";
}

Eigen::Vector3d alignedPosition(const AteResult& r, const StampedPose& est) {
  return (r.S_gt_est * est.t_world_body.homogeneous()).head<3>();
}

namespace {
std::optional<Eigen::Matrix4d> align(const std::vector<Eigen::Vector3d>& src, const std::vector<Eigen::Vector3d>& dst,
                                     Alignment mode) {
  if (mode == Alignment::None) return Eigen::Matrix4d::Identity();
  if (mode == Alignment::Se3 || mode == Alignment::Sim3) return alignSpatial(src, dst, mode == Alignment::Sim3);
  std::vector<Eigen::Vector2d> src2, dst2;
  for (std::size_t i = 0; i < src.size(); ++i) {
    src2.push_back(src[i].head<2>());
    dst2.push_back(dst[i].head<2>());
  }
  const auto T = alignPlanar(src2, dst2);
  if (!T) return std::nullopt;
  Eigen::Matrix4d S = Eigen::Matrix4d::Identity();
  S.topLeftCorner<2, 2>() = T->rotation();
  S.block<2, 1>(0, 3) = T->translation();
  return S;
}
}  // namespace

AteResult computeAte(const Trajectory& est, const Trajectory& gt, const AteParams& params) {
  AteResult r;
  r.alignment = params.alignment;
  r.est_poses = est.size();
  r.gt_poses = gt.size();
  // 1. Associate by stamp.
  r.pairs = associateByStamp(est, gt, params.max_dt_s);
  if (r.pairs.size() < std::max<std::size_t>(params.min_pairs, 3)) {
    r.status = AteStatus::TooFewAssociations;
    return r;
  }
  // 2. Align the estimated positions onto the ground truth.
  std::vector<Eigen::Vector3d> src, dst;
  for (const auto& p : r.pairs) {
    src.push_back(est[p.est].t_world_body);
    dst.push_back(gt[p.gt].t_world_body);
  }
  const auto S = align(src, dst, params.alignment);
  if (!S) {
    r.status = AteStatus::DegenerateAlignment;
    return r;
  }
  r.S_gt_est = *S;
  r.scale = S->topLeftCorner<3, 3>().col(0).norm();
  const Eigen::Matrix3d R_gt_est = S->topLeftCorner<3, 3>() / r.scale;
  r.T_gt_est = common::Pose2((*S)(0, 3), (*S)(1, 3), std::atan2(R_gt_est(1, 0), R_gt_est(0, 0)));
  // 3. Residuals after alignment.
  for (std::size_t k = 0; k < r.pairs.size(); ++k) {
    const StampedPose& e = est[r.pairs[k].est];
    const StampedPose& g = gt[r.pairs[k].gt];
    r.translation_errors_m.push_back((alignedPosition(r, e) - dst[k]).norm());
    const Eigen::Matrix3d dR = g.q_world_body.toRotationMatrix().transpose() * R_gt_est * e.q_world_body.toRotationMatrix();
    r.rotation_errors_deg.push_back(Eigen::AngleAxisd(dR).angle() * 180.0 / M_PI);
  }
  r.translation_m = errorStats(r.translation_errors_m);
  r.rotation_deg = errorStats(r.rotation_errors_deg);
  return r;
}

}  // namespace slamnav::eval
