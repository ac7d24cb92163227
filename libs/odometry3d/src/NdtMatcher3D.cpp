#include "slamnav/odometry3d/NdtMatcher3D.h"

#include <cmath>

#include "GaussNewton3D.h"

namespace slamnav::odometry3d {

namespace {
Eigen::Matrix3d skew(const Eigen::Vector3d& w) {
  Eigen::Matrix3d S;
  S << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
  return S;
}

/// Magnusson's thesis eq. (6.8): the Gaussian-plus-uniform mixture fitted by
/// -d1 exp(-d2 m / 2), m the squared Mahalanobis distance.
struct NdtConstants {
  double d1, d2;
};
NdtConstants ndtConstants(double outlier_ratio, double cell_m) {
  const double c1 = 10.0 * (1.0 - outlier_ratio);
  const double c2 = outlier_ratio / (cell_m * cell_m * cell_m);
  const double d3 = -std::log(c2);
  const double d1 = -std::log(c1 + c2) - d3;
  const double d2 = -2.0 * std::log((-std::log(c1 * std::exp(-0.5) + c2) - d3) / d1);
  return {d1, d2};
}

/// Gauss-Newton form of the score's Hessian: each point-cell pair is a Mahalanobis
/// residual weighted by the score's slope w = -d1 d2 exp(-d2 m / 2) (IRLS on
/// Magnusson's score; the indefinite second-order term is dropped, so H is PSD).
detail::LinearSystem6 ndtSystem(const Eigen::Matrix3Xf& source, const Target3D& target, const Eigen::Isometry3d& T,
                                const NdtConstants& k) {
  detail::LinearSystem6 sys;
  const Eigen::Matrix3d R = T.rotation();
  std::vector<const NdtCell*> cells;
  cells.reserve(7);
  Eigen::Matrix<double, 3, 6> J;
  for (Eigen::Index i = 0; i < source.cols(); ++i) {
    const Eigen::Vector3d p = source.col(i).cast<double>();
    const Eigen::Vector3d q = T * p;
    target.cellsAround(q, cells);
    if (cells.empty()) continue;
    J.leftCols<3>() = R;
    J.rightCols<3>() = -R * skew(p);
    bool used = false;
    for (const NdtCell* c : cells) {
      const Eigen::Vector3d e = q - c->mean;
      const Eigen::Vector3d Ce = c->inv_cov * e;
      const double m = e.dot(Ce);
      const double w = -k.d1 * k.d2 * std::exp(-0.5 * k.d2 * m);
      if (w < 1e-8) continue;
      sys.H += w * J.transpose() * c->inv_cov * J;
      sys.g += w * J.transpose() * Ce;
      used = true;
    }
    if (used) ++sys.pairs;
  }
  return sys;
}
}  // namespace

Registration3DResult NdtMatcher3D::align(const Cloud3& source, const Target3D& target, const Eigen::Isometry3d& guess,
                                         const AlignOptions& opt) const {
  if (source.size() < std::size_t(p_.min_correspondences) || target.empty()) {
    Registration3DResult r;
    r.T_target_source = guess;
    r.termination = termination::kTooFewPoints;
    return r;
  }
  const NdtConstants k = ndtConstants(p_.ndt_outlier_ratio, target.params().voxel_m);
  const double L = detail::rmsRadius(source.xyz);
  const detail::GnOutcome gn = detail::runGaussNewton(
      guess, p_, p_.ndt_max_iterations, L, opt,
      [&](const Eigen::Isometry3d& T) { return ndtSystem(source.xyz, target, T, k); });
  return detail::finish(source, target, guess, gn, p_);
}

}  // namespace slamnav::odometry3d
