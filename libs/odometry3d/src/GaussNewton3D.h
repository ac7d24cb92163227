// Internal: the SE(3) Gauss-Newton loop shared by ICP and NDT, with the prior
// as an extra residual and degeneracy-aware steps (solution remapping: Zhang,
// Kaess & Singh, "On degeneracy of optimization-based state estimation
// problems", ICRA 2016). Perturbation: T * (Exp(phi), rho), tangent (rho, phi).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "slamnav/odometry/ObservableStep.h"
#include "slamnav/odometry3d/Registration3D.h"

namespace slamnav::odometry3d::detail {

/// One point-to-plane pair for the localizability analysis (source/base frame).
struct PlanePair {
  Eigen::Vector3f normal;  ///< target normal rotated into the source frame (m = R^T n)
  Eigen::Vector3f moment;  ///< (p x m) / |p|: the normalised rotation Jacobian, |.| <= 1
  float weight = 1;
};

struct LinearSystem6 {
  Matrix6d H = Matrix6d::Zero();
  Vector6d g = Vector6d::Zero();
  std::size_t pairs = 0;
  Matrix6d H_plane = Matrix6d::Zero();  ///< the point-to-plane part: what the geometry constrains
  std::size_t plane_pairs = 0;
  double sum2_plane = 0;  ///< squared point-to-plane residuals
  double sum2_point = 0;  ///< squared nearest-neighbour distances
  double sum2_residual = 0;  ///< squared residuals: point-to-plane where a normal exists, else point-to-point
  std::vector<PlanePair> plane_list;  ///< filled when icpSystem is asked to
};

/// X-ICP-style localizability of a set of plane pairs (see Matcher3DParams::degeneracy_min_support).
struct Localizability {
  Vector6d support = Vector6d::Zero();  ///< translation axes 0..2, rotation axes 3..5
  Eigen::Matrix<double, 3, 6> axes = Eigen::Matrix<double, 3, 6>::Zero();
  int degenerate_dims = 0;
  Matrix6d basis = Matrix6d::Zero();  ///< scaled tangent: degenerate columns first, then the observable ones
};
Localizability localizability(const std::vector<PlanePair>& pairs, double alignment, double min_support);

/// Gauss-Newton step of H d = -g restricted to the span of basis columns [first, 6) (scaled tangent).
Vector6d solveInSubspace(const Matrix6d& H, const Vector6d& g, const Matrix6d& basis, int first, double L);

using Step6 = odometry::ObservableStep<6>;

/// T * (Exp(phi), rho).
Eigen::Isometry3d plus(const Eigen::Isometry3d& T, const Vector6d& d);
/// d with plus(A, d) = B.
Vector6d minus(const Eigen::Isometry3d& A, const Eigen::Isometry3d& B);
/// RMS norm of the source points (lever arm of a rotation; scales the tangent).
double rmsRadius(const Eigen::Matrix3Xf& pts);

/// Degenerate directions of the geometry part H_geom (scaled tangent
/// diag(1,1,1,L,L,L)): eigenvalue <= ratio * largest. Then a Gauss-Newton step
/// of H d = -g restricted to the others.
Step6 solveStep(const Matrix6d& H, const Vector6d& g, const Matrix6d& H_geom, double L, double ratio);

/// Point-to-plane (point-to-point where the target has no normal) system at T.
LinearSystem6 icpSystem(const Eigen::Matrix3Xf& source, const Target3D& target, const Eigen::Isometry3d& T,
                        double max_dist_m, const std::string& kernel, double kernel_scale_m,
                        double point_weight = 1.0, bool collect_pairs = false);

/// The prior residual minus(guess, T) with information Lambda (Jacobian ~ identity).
void addPrior(LinearSystem6& sys, const Eigen::Isometry3d& guess, const Eigen::Isometry3d& T, const Matrix6d& Lambda);

struct GnOutcome {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  int iterations = 0;
  bool converged = false;
  bool too_few_pairs = false;
};

template <class BuildSystem>
GnOutcome runGaussNewton(const Eigen::Isometry3d& guess, const Matcher3DParams& p, int max_iterations, double L,
                         const AlignOptions& opt, BuildSystem&& build) {
  GnOutcome out;
  out.T = guess;
  for (int it = 0; it < max_iterations; ++it) {
    out.iterations = it + 1;
    LinearSystem6 sys = build(out.T);
    if (sys.pairs < std::size_t(p.min_correspondences)) {
      out.too_few_pairs = true;
      return out;
    }
    const Matrix6d H_geom = sys.plane_pairs >= 6 ? sys.H_plane : sys.H;
    addPrior(sys, guess, out.T, opt.prior_information);
    Vector6d delta;
    if (p.degeneracy_min_support > 0 && !sys.plane_list.empty()) {
      // Localizability: no update along what the planes do not support (solution remapping).
      const Localizability loc = localizability(sys.plane_list, p.degeneracy_alignment, p.degeneracy_min_support);
      delta = solveInSubspace(sys.H, sys.g, loc.basis, loc.degenerate_dims, L);
    } else {
      const double ratio = p.degeneracy_min_support > 0 ? 0.0 : p.degeneracy_eigen_ratio;
      delta = solveStep(sys.H, sys.g, H_geom, L, ratio).delta;
    }
    out.T = plus(out.T, delta);
    if (delta.head<3>().norm() < p.convergence_translation_m &&
        delta.tail<3>().norm() < p.convergence_rotation_rad) {
      out.converged = true;
      return out;
    }
  }
  return out;
}

/// T with its offset from `guess` removed along the degenerate directions.
Eigen::Isometry3d keepGuessAlong(const Eigen::Isometry3d& guess, const Eigen::Isometry3d& T, const Matrix6d& basis,
                                 int dims, double L);

/// Quality, degeneracy handling, gates and termination for a finished optimisation.
Registration3DResult finish(const Cloud3& source, const Target3D& target, const Eigen::Isometry3d& guess,
                            const GnOutcome& gn, const Matcher3DParams& p);

}  // namespace slamnav::odometry3d::detail
