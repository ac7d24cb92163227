#include "GaussNewton3D.h"

#include <cmath>

#include "slamnav/odometry/RobustKernel.h"
#include "slamnav/odometry3d/Deskew.h"

namespace slamnav::odometry3d::detail {

namespace {
Eigen::Matrix3d skew(const Eigen::Vector3d& w) {
  Eigen::Matrix3d S;
  S << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
  return S;
}
Eigen::Matrix3d expSo3(const Eigen::Vector3d& w) {
  const double a = w.norm();
  return a < 1e-12 ? Eigen::Matrix3d(Eigen::Matrix3d::Identity() + skew(w))
                   : Eigen::AngleAxisd(a, w / a).toRotationMatrix();
}
Vector6d scaleOf(double L) {
  Vector6d s;
  s << 1, 1, 1, Eigen::Vector3d::Constant(1.0 / std::max(L, 1e-3));
  return s;
}
}  // namespace

Eigen::Isometry3d plus(const Eigen::Isometry3d& T, const Vector6d& d) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = T.rotation() * expSo3(d.tail<3>());
  // Re-orthonormalise: thousands of compositions in a long run.
  out.linear() = Eigen::Quaterniond(out.rotation()).normalized().toRotationMatrix();
  out.translation() = T.translation() + T.rotation() * d.head<3>();
  return out;
}

Vector6d minus(const Eigen::Isometry3d& A, const Eigen::Isometry3d& B) {
  Vector6d d;
  d.head<3>() = A.rotation().transpose() * (B.translation() - A.translation());
  const Eigen::AngleAxisd aa(A.rotation().transpose() * B.rotation());
  d.tail<3>() = aa.angle() * aa.axis();
  return d;
}

double rmsRadius(const Eigen::Matrix3Xf& pts) {
  if (pts.cols() == 0) return 1.0;
  return std::sqrt(double(pts.colwise().squaredNorm().sum()) / double(pts.cols()));
}

Step6 solveStep(const Matrix6d& H, const Vector6d& g, const Matrix6d& H_geom, double L, double ratio) {
  return odometry::solveObservableStep<6>(H, g, H_geom, scaleOf(L), ratio);
}

LinearSystem6 icpSystem(const Eigen::Matrix3Xf& source, const Target3D& target, const Eigen::Isometry3d& T,
                        double max_dist_m, const std::string& kernel_name, double kernel_scale_m,
                        double point_weight) {
  const odometry::RobustKernel kernel{odometry::kernelFromString(kernel_name), kernel_scale_m};
  const Eigen::Matrix3d R = T.rotation();
  const Eigen::Matrix3f Rf = R.cast<float>();
  const Eigen::Vector3f tf = T.translation().cast<float>();
  LinearSystem6 sys;
  Eigen::Matrix<double, 3, 6> J;
  for (Eigen::Index i = 0; i < source.cols(); ++i) {
    const Eigen::Vector3f qf = Rf * source.col(i) + tf;
    const auto nb = target.nearest(qf, float(max_dist_m));
    if (!nb) continue;
    const Eigen::Vector3d p = source.col(i).cast<double>();
    const Eigen::Vector3d e = (qf - nb->point).cast<double>();
    // d(T (Exp(phi), rho) p) = R rho - R [p]x phi
    J.leftCols<3>() = R;
    J.rightCols<3>() = -R * skew(p);
    if (nb->has_normal) {
      const Eigen::Vector3d n = nb->normal.cast<double>();
      const Eigen::Matrix<double, 1, 6> j = n.transpose() * J;
      const double r = n.dot(e);
      const double w = kernel.weight(r);
      const Matrix6d jj = j.transpose() * j;
      sys.H += w * jj;
      sys.g += w * j.transpose() * r;
      sys.H_plane += w * jj;
      sys.sum2_plane += r * r;
      sys.sum2_residual += r * r;
      ++sys.plane_pairs;
    } else {
      // Point-to-point only as a weak helper: against a differently sampled
      // target it pulls towards the sample pattern (a bias of millimetres).
      const double w = point_weight * kernel.weight(e.norm());
      sys.H += w * J.transpose() * J;
      sys.g += w * J.transpose() * e;
      sys.sum2_residual += e.squaredNorm();
    }
    sys.sum2_point += nb->distance2;
    ++sys.pairs;
  }
  return sys;
}

void addPrior(LinearSystem6& sys, const Eigen::Isometry3d& guess, const Eigen::Isometry3d& T, const Matrix6d& L) {
  if (L.isZero(0)) return;
  sys.H += L;
  sys.g += L * minus(guess, T);
}

Eigen::Isometry3d keepGuessAlong(const Eigen::Isometry3d& guess, const Eigen::Isometry3d& T, const Matrix6d& basis,
                                 int dims, double L) {
  const Vector6d s = scaleOf(L);
  Vector6d ds = s.cwiseInverse().asDiagonal() * minus(guess, T);  // scaled coordinates
  for (int i = 0; i < dims; ++i) ds -= basis.col(i) * basis.col(i).dot(ds);
  return plus(guess, s.asDiagonal() * ds);
}

Registration3DResult finish(const Cloud3& source, const Target3D& target, const Eigen::Isometry3d& guess,
                            const GnOutcome& gn, const Matcher3DParams& p) {
  Registration3DResult r = evaluateAlignment3D(source, target, gn.T, p);
  r.T_target_source = gn.T;
  if (r.degenerate_dims > 0) {
    // What moved the pose along an unobservable direction is noise (NDT cell
    // aliasing in a corridor): keep the guess (the prior) there.
    const Eigen::Isometry3d T = keepGuessAlong(guess, gn.T, r.degenerate_basis, r.degenerate_dims, rmsRadius(source.xyz));
    r = evaluateAlignment3D(source, target, T, p);
    r.T_target_source = T;
  }
  r.iterations = gn.iterations;
  const Vector6d d = minus(guess, r.T_target_source);
  r.converged = false;
  if (gn.too_few_pairs)
    r.termination = termination::kTooFewCorrespondences;
  else if (d.head<3>().norm() > p.max_correction_m || d.tail<3>().norm() > p.max_correction_deg * M_PI / 180)
    r.termination = termination::kDiverged;
  else if (r.overlap < p.min_overlap)
    r.termination = termination::kLowOverlap;
  else if (r.fitness_m > p.max_fitness_m)
    r.termination = termination::kPoorFitness;
  else {
    r.termination = gn.converged ? termination::kConverged : termination::kMaxIterations;
    r.converged = true;
  }
  return r;
}

}  // namespace slamnav::odometry3d::detail

namespace slamnav::odometry3d {

Registration3DResult evaluateAlignment3D(const Cloud3& source, const Target3D& target, const Eigen::Isometry3d& T,
                                         const Matcher3DParams& p) {
  Registration3DResult q;
  q.T_target_source = T;
  q.termination = termination::kTooFewPoints;
  if (source.empty() || target.empty()) return q;
  const detail::LinearSystem6 sys = detail::icpSystem(source.xyz, target, T, p.inlier_distance_m, "none", 1.0);
  q.overlap = double(sys.pairs) / double(source.size());
  if (sys.pairs == 0) return q;
  q.fitness_m = std::sqrt(sys.sum2_residual / double(sys.pairs));
  const Matrix6d& Hg = sys.plane_pairs >= 6 ? sys.H_plane : sys.H;
  const double dof = std::max(1.0, double(sys.plane_pairs) - 6.0);
  const double sigma2 = std::max(sys.sum2_plane / dof, p.min_residual_sigma_m * p.min_residual_sigma_m);
  q.information = Hg / sigma2;
  const detail::Step6 probe =
      detail::solveStep(sys.H, sys.g, Hg, detail::rmsRadius(source.xyz), p.degeneracy_eigen_ratio);
  q.degenerate_dims = probe.degenerate_dims;
  q.degenerate_basis = probe.basis;
  q.degenerate = probe.degenerate_dims > 0;
  q.termination.clear();
  return q;
}

}  // namespace slamnav::odometry3d
