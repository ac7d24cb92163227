#include "slamnav/navigation/MatchConfidence.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>

namespace slamnav::navigation {

double matchFitQuality(const odometry::MatchResult& m, const LocalizerParams& p) {
  if (!m.success()) return 0.0;
  const double fit = m.fitness_m / p.fitness_scale_m;
  return std::clamp(m.overlap * std::exp(-0.5 * fit * fit), 0.0, 1.0);
}

Eigen::Matrix3d posteriorCovariance(const odometry::MatchResult& m, const Eigen::Matrix3d& prior) {
  const Eigen::Matrix3d info = prior.inverse() + m.information;
  return info.inverse();
}

double matchConfidence(const odometry::MatchResult& m, const LocalizerParams& p, const Eigen::Matrix3d& prior) {
  if (!m.success()) return 0.0;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(posteriorCovariance(m, prior).topLeftCorner<2, 2>());
  const double var_xy = std::max(0.0, es.eigenvalues().maxCoeff());
  const double pos = var_xy / (p.position_std_scale_m * p.position_std_scale_m);
  const double c = matchFitQuality(m, p) * std::exp(-0.5 * pos) * std::pow(p.degenerate_penalty, m.degenerate_dims);
  return std::clamp(c, 0.0, 1.0);
}

}  // namespace slamnav::navigation
