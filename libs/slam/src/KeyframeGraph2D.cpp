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
      inc_(std::make_unique<backend::IncrementalOptimizer>()),
      odom_kernel_(backend::makeRobustKernel(params.odom_kernel, params.odom_kernel_width)),
      loop_kernel_(backend::makeRobustKernel(params.loop_kernel, params.loop_kernel_width)) {}

std::size_t KeyframeGraph2D::addKeyframe(const Pose2& T_map_kf) {
  const std::size_t k = poses_.size();
  batch_.reset();
  inc_->addVariable(backend::Variable::makeSe2(backend::Key(k), T_map_kf.x, T_map_kf.y, T_map_kf.yaw, k == 0));
  poses_.push_back(T_map_kf);
  return k;
}

void KeyframeGraph2D::addOdometry(std::size_t from, std::size_t to, const Pose2& T) {
  const double d = std::hypot(T.x, T.y);
  const double sxy = params_.odom_sigma_xy_m + params_.odom_sigma_xy_per_m * d;
  const double syaw = (params_.odom_sigma_yaw_deg + params_.odom_sigma_yaw_per_m_deg * d) * M_PI / 180.0;
  const Eigen::Matrix3d info = Eigen::Vector3d(1 / (sxy * sxy), 1 / (sxy * sxy), 1 / (syaw * syaw)).asDiagonal();
  batch_.reset();
  Edge e;
  e.from = from, e.to = to, e.z = Eigen::Vector3d(T.x, T.y, T.yaw), e.info = info;
  edges_.push_back(e);
  addEdgeFactor(edges_.size() - 1);
}

void KeyframeGraph2D::addEdgeFactor(std::size_t i) {
  Edge& e = edges_[i];
  e.factor = inc_->graph().factors().size();
  inc_->addFactor(std::make_shared<backend::RelativePoseFactor2>(
                      backend::Key(e.from), backend::Key(e.to), e.z, e.info,
                      e.loop ? backend::FactorRole::LoopClosure : backend::FactorRole::Odometry),
                  e.loop ? loop_kernel_ : odom_kernel_);
}

std::size_t KeyframeGraph2D::addLoop(std::size_t from, std::size_t to, const Pose2& T,
                              const Eigen::Matrix3d& information) {
  Eigen::Matrix3d info = 0.5 * (information + information.transpose()) * params_.loop_information_scale;
  // A loop edge must never be singular: floor the eigenvalues (seed 000 §4.1).
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(info);
  const Eigen::Vector3d ev = es.eigenvalues().cwiseMax(1e-6);
  info = es.eigenvectors() * ev.asDiagonal() * es.eigenvectors().transpose();
  batch_.reset();
  Edge e;
  e.from = from, e.to = to, e.z = Eigen::Vector3d(T.x, T.y, T.yaw), e.info = info, e.loop = true;
  edges_.push_back(e);
  addEdgeFactor(edges_.size() - 1);
  loop_edges_.push_back(edges_.size() - 1);
  return loop_edges_.size() - 1;
}

std::size_t KeyframeGraph2D::loopCount() const {
  std::size_t n = 0;
  for (const std::size_t e : loop_edges_) n += edges_[e].active ? 1 : 0;
  return n;
}

void KeyframeGraph2D::removeLoop(std::size_t id, const std::vector<Pose2>& T_map_kf,
                                 const backend::OptimizerParams* batch) {
  edges_.at(loop_edges_.at(id)).active = false;
  // The incremental optimiser cannot drop a factor: rebuild it from the given estimate with every
  // edge still active (same order, so the result does not depend on when the loop was removed).
  batch_.reset();
  inc_ = std::make_unique<backend::IncrementalOptimizer>();
  for (std::size_t k = 0; k < poses_.size(); ++k) {
    const Pose2& p = T_map_kf.at(k);
    inc_->addVariable(backend::Variable::makeSe2(backend::Key(k), p.x, p.y, p.yaw, k == 0));
  }
  for (std::size_t i = 0; i < edges_.size(); ++i)
    if (edges_[i].active) addEdgeFactor(i);
  if (batch) {
    poses_ = T_map_kf;
    optimize(*batch);
  } else {
    inc_->update();
    refreshPoses(inc_->graph());
  }
}

LoopEdge2 KeyframeGraph2D::loopEdge(std::size_t id) const {
  const Edge& e = edges_.at(loop_edges_.at(id));
  return {e.from, e.to, Pose2(e.z.x(), e.z.y(), e.z.z()), e.info};
}

double KeyframeGraph2D::loopChi2(std::size_t id) const {
  const Edge& e = edges_.at(loop_edges_.at(id));
  if (!e.active) return -1;
  const backend::PoseGraph& g = graph();
  return g.factors()[e.factor].factor->chi2(g.refs(e.factor, g.variables()));
}

void KeyframeGraph2D::refreshPoses(const backend::PoseGraph& g) {
  for (std::size_t k = 0; k < poses_.size(); ++k) {
    const auto& v = g.variable(backend::Key(k));
    poses_[k] = Pose2(v.se2.x(), v.se2.y(), v.se2.z());
  }
}

std::size_t KeyframeGraph2D::update() {
  const backend::UpdateResult r = inc_->update();
  if (r.solved) {
    refreshPoses(inc_->graph());
  } else {
    // Leaves placed by composition: only the newest pose can have changed.
    const auto& v = inc_->variable(backend::Key(poses_.size() - 1));
    poses_.back() = Pose2(v.se2.x(), v.se2.y(), v.se2.z());
  }
  return r.moved.size();
}

backend::OptimizeResult KeyframeGraph2D::optimize(const backend::OptimizerParams& params) {
  auto g = std::make_unique<backend::PoseGraph>(inc_->graph());
  backend::OptimizeResult r = backend::optimize(*g, params);
  g->setValues(r.values);
  refreshPoses(*g);
  batch_ = std::move(g);
  return r;
}

std::optional<Eigen::Matrix2d> KeyframeGraph2D::positionCovariance(std::size_t k) {
  const auto m = inc_->marginalCovariance({backend::Key(k)});
  if (!m) return std::nullopt;
  return Eigen::Matrix2d(m->block(0).topLeftCorner<2, 2>());
}

std::vector<double> KeyframeGraph2D::loopWeights() const {
  std::vector<double> w;
  const backend::PoseGraph& g = graph();
  for (const std::size_t i : loop_edges_) {
    if (!edges_[i].active) {
      w.push_back(-1);
      continue;
    }
    const std::size_t f = edges_[i].factor;
    const auto& e = g.factors()[f];
    const double chi2 = e.factor->chi2(g.refs(f, g.variables()));
    w.push_back(e.kernel ? e.kernel->evaluate(chi2).weight : 1.0);
  }
  return w;
}

}  // namespace slamnav::slam
