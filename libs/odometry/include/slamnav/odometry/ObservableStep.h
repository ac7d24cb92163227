// A Gauss-Newton step restricted to the directions the geometry constrains
// (solution remapping: Zhang, Kaess & Singh, "On degeneracy of
// optimization-based state estimation problems", ICRA 2016), shared by the
// 2D (N = 3) and 3D (N = 6) matchers.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Eigenvalues>

namespace slamnav::odometry {

template <int N>
struct ObservableStep {
  Eigen::Matrix<double, N, 1> delta = Eigen::Matrix<double, N, 1>::Zero();
  int degenerate_dims = 0;
  Eigen::Matrix<double, N, N> basis = Eigen::Matrix<double, N, N>::Zero();  ///< first degenerate_dims columns
};

/// Solves H δ = −g in coordinates scaled by diag(scale) (so that translation
/// and rotation eigenvalues compare fairly); directions whose eigenvalue of the
/// scaled H_geom is below eigen_ratio × the largest get no update and are
/// returned in basis.
template <int N>
ObservableStep<N> solveObservableStep(const Eigen::Matrix<double, N, N>& H, const Eigen::Matrix<double, N, 1>& g,
                                      const Eigen::Matrix<double, N, N>& H_geom,
                                      const Eigen::Matrix<double, N, 1>& scale, double eigen_ratio) {
  using MatrixN = Eigen::Matrix<double, N, N>;
  const MatrixN Hs = scale.asDiagonal() * H * scale.asDiagonal();
  const Eigen::Matrix<double, N, 1> gs = scale.asDiagonal() * g;
  Eigen::SelfAdjointEigenSolver<MatrixN> es(scale.asDiagonal() * H_geom * scale.asDiagonal());
  const auto& lambda = es.eigenvalues();  // ascending
  const double top = lambda(N - 1);
  ObservableStep<N> step;
  Eigen::Matrix<double, N, Eigen::Dynamic> P(N, 0);  // observable directions
  for (int i = 0; i < N; ++i) {
    const bool weak = top <= 0 || lambda(i) <= eigen_ratio * top || lambda(i) <= 1e-12 * (1 + top);
    if (weak) {
      step.basis.col(step.degenerate_dims++) = es.eigenvectors().col(i);
    } else {
      P.conservativeResize(N, P.cols() + 1);
      P.col(P.cols() - 1) = es.eigenvectors().col(i);
    }
  }
  if (P.cols() == 0) return step;
  const Eigen::MatrixXd Hp = P.transpose() * Hs * P;
  const Eigen::VectorXd y = Hp.ldlt().solve(-(P.transpose() * gs));
  step.delta = scale.asDiagonal() * (P * y);
  return step;
}

}  // namespace slamnav::odometry
