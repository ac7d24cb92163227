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
  batch_.reset();
  inc_.addVariable(backend::Variable::makeSe2(backend::Key(k), T_map_kf.x, T_map_kf.y, T_map_kf.yaw, k == 0));
  poses_.push_back(T_map_kf);
  return k;
}

void KeyframeGraph2D::addOdometry(std::size_t from, std::size_t to, const Pose2& T) {
  const double d = std::hypot(T.x, T.y);
  const double sxy = params_.odom_sigma_xy_m + params_.odom_sigma_xy_per_m * d;
  const double syaw = (params_.odom_sigma_yaw_deg + params_.odom_sigma_yaw_per_m_deg * d) * M_PI / 180.0;
  const Eigen::Matrix3d info = Eigen::Vector3d(1 / (sxy * sxy), 1 / (sxy * sxy), 1 / (syaw * syaw)).asDiagonal();
  batch_.reset();
  inc_.addFactor(std::make_shared<backend::RelativePoseFactor2>(backend::Key(from), backend::Key(to),
                                                                Eigen::Vector3d(T.x, T.y, T.yaw), info,
                                                                backend::FactorRole::Odometry),
                 odom_kernel_);
}

void KeyframeGraph2D::addLoop(std::size_t from, std::size_t to, const Pose2& T,
                              const Eigen::Matrix3d& information) {
  Eigen::Matrix3d info = 0.5 * (information + information.transpose()) * params_.loop_information_scale;
  // A loop edge must never be singular: floor the eigenvalues (seed 000 §4.1).
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(info);
  const Eigen::Vector3d ev = es.eigenvalues().cwiseMax(1e-6);
  info = es.eigenvectors() * ev.asDiagonal() * es.eigenvectors().transpose();
  batch_.reset();
  loop_factors_.push_back(inc_.graph().factors().size());
  inc_.addFactor(std::make_shared<backend::RelativePoseFactor2>(backend::Key(from), backend::Key(to),
                                                                Eigen::Vector3d(T.x, T.y, T.yaw), info,
                                                                backend::FactorRole::LoopClosure),
                 loop_kernel_);
}

void KeyframeGraph2D::refreshPoses(const backend::PoseGraph& g) {
  for (std::size_t k = 0; k < poses_.size(); ++k) {
    const auto& v = g.variable(backend::Key(k));
    poses_[k] = Pose2(v.se2.x(), v.se2.y(), v.se2.z());
  }
}

std::size_t KeyframeGraph2D::update() {
  const backend::UpdateResult r = inc_.update();
  if (r.solved) {
    refreshPoses(inc_.graph());
  } else {
    // Leaves placed by composition: only the newest pose can have changed.
    const auto& v = inc_.variable(backend::Key(poses_.size() - 1));
    poses_.back() = Pose2(v.se2.x(), v.se2.y(), v.se2.z());
  }
  return r.moved.size();
}

backend::OptimizeResult KeyframeGraph2D::optimize(const backend::OptimizerParams& params) {
  auto g = std::make_unique<backend::PoseGraph>(inc_.graph());
  backend::OptimizeResult r = backend::optimize(*g, params);
  g->setValues(r.values);
  refreshPoses(*g);
  batch_ = std::move(g);
  return r;
}

std::optional<Eigen::Matrix2d> KeyframeGraph2D::positionCovariance(std::size_t k) {
  const auto m = inc_.marginalCovariance({backend::Key(k)});
  if (!m) return std::nullopt;
  return Eigen::Matrix2d(m->block(0).topLeftCorner<2, 2>());
}

std::vector<double> KeyframeGraph2D::loopWeights() const {
  std::vector<double> w;
  const backend::PoseGraph& g = graph();
  for (const std::size_t f : loop_factors_) {
    const auto& e = g.factors()[f];
    const double chi2 = e.factor->chi2(g.refs(f, g.variables()));
    w.push_back(e.kernel ? e.kernel->evaluate(chi2).weight : 1.0);
  }
  return w;
}

}  // namespace slamnav::slam
