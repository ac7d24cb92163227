#include "slamnav/slam/KeyframeGraph2D.h"

#include <Eigen/Eigenvalues>
#include <cmath>

#include "slamnav/backend/RelativePoseFactor.h"
#include "slamnav/backend/RobustKernel.h"

namespace slamnav::slam {

using common::Pose2;

void GraphParams::validate() const {}

KeyframeGraph2D::KeyframeGraph2D(const GraphParams& params)
    : params_(params),
      odom_kernel_(backend::makeRobustKernel(params.odom_kernel, params.odom_kernel_width)),
      loop_kernel_(backend::makeRobustKernel(params.loop_kernel, params.loop_kernel_width)) {}

std::size_t KeyframeGraph2D::addKeyframe(const Pose2& T_map_kf) {
  const std::size_t k = poses_.size();
  graph_.addVariable(backend::Variable::makeSe2(backend::Key(k), T_map_kf.x, T_map_kf.y, T_map_kf.yaw, k == 0));
  poses_.push_back(T_map_kf);
  return k;
}

void KeyframeGraph2D::addOdometry(std::size_t from, std::size_t to, const Pose2& T) {
  const double d = std::hypot(T.x, T.y);
  const double sxy = params_.odom_sigma_xy_m + params_.odom_sigma_xy_per_m * d;
  const double syaw = (params_.odom_sigma_yaw_deg + params_.odom_sigma_yaw_per_m_deg * d) * M_PI / 180.0;
  const Eigen::Matrix3d info = Eigen::Vector3d(1 / (sxy * sxy), 1 / (sxy * sxy), 1 / (syaw * syaw)).asDiagonal();
  graph_.addFactor(std::make_shared<backend::RelativePoseFactor2>(backend::Key(from), backend::Key(to),
                                                                  Eigen::Vector3d(T.x, T.y, T.yaw), info,
                                                                  backend::FactorRole::Odometry),
                   odom_kernel_, "odometry " + std::to_string(from) + "-" + std::to_string(to));
}

void KeyframeGraph2D::addLoop(std::size_t from, std::size_t to, const Pose2& T,
                              const Eigen::Matrix3d& information) {
  Eigen::Matrix3d info = 0.5 * (information + information.transpose()) * params_.loop_information_scale;
  // A loop edge must never be singular: floor the eigenvalues (seed 000 §4.1).
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(info);
  const Eigen::Vector3d ev = es.eigenvalues().cwiseMax(1e-6);
  info = es.eigenvectors() * ev.asDiagonal() * es.eigenvectors().transpose();
  const std::size_t f = graph_.addFactor(
      std::make_shared<backend::RelativePoseFactor2>(backend::Key(from), backend::Key(to),
                                                     Eigen::Vector3d(T.x, T.y, T.yaw), info,
                                                     backend::FactorRole::LoopClosure),
      loop_kernel_, "loop " + std::to_string(from) + "-" + std::to_string(to));
  loop_factors_.push_back(f);
  ++loops_;
}

backend::OptimizeResult KeyframeGraph2D::optimize(const backend::OptimizerParams& params) {
  backend::OptimizeResult r = backend::optimize(graph_, params);
  graph_.setValues(r.values);
  for (std::size_t k = 0; k < poses_.size(); ++k) {
    const auto& v = graph_.variables()[k];
    poses_[k] = Pose2(v.se2.x(), v.se2.y(), v.se2.z());
  }
  return r;
}

std::vector<double> KeyframeGraph2D::loopWeights() const {
  std::vector<double> w;
  for (const std::size_t f : loop_factors_) {
    const auto& e = graph_.factors()[f];
    const double chi2 = e.factor->chi2(graph_.refs(f, graph_.variables()));
    w.push_back(e.kernel ? e.kernel->evaluate(chi2).weight : 1.0);
  }
  return w;
}

}  // namespace slamnav::slam
