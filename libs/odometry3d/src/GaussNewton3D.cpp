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

Localizability localizability(const std::vector<PlanePair>& pairs, double alignment, double min_support) {
  Localizability out;
  Eigen::Matrix3d Ht = Eigen::Matrix3d::Zero(), Hr = Eigen::Matrix3d::Zero();
  for (const PlanePair& q : pairs) {
    const Eigen::Vector3d m = q.normal.cast<double>(), k = q.moment.cast<double>();
    Ht += q.weight * m * m.transpose();
    Hr += q.weight * k * k.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> et(Ht), er(Hr);
  out.axes.leftCols<3>() = et.eigenvectors();
  out.axes.rightCols<3>() = er.eigenvectors();
  const Eigen::Matrix<float, 3, 6> A = out.axes.cast<float>();
  const float tau = float(alignment);
  for (const PlanePair& q : pairs)
    for (int a = 0; a < 6; ++a) {
      const float c = std::abs((a < 3 ? q.normal : q.moment).dot(A.col(a)));
      if (c >= tau) out.support(a) += q.weight;
    }
  // Degenerate columns first, then the observable ones (pure translation / rotation axes).
  int next = 0;
  for (int pass = 0; pass < 2; ++pass)
    for (int a = 0; a < 6; ++a) {
      const bool weak = out.support(a) < min_support;
      if (weak != (pass == 0)) continue;
      Vector6d col = Vector6d::Zero();
      if (a < 3) col.head<3>() = out.axes.col(a);
      else col.tail<3>() = out.axes.col(a);
      out.basis.col(next++) = col;
      if (weak) ++out.degenerate_dims;
    }
  return out;
}

Vector6d solveInSubspace(const Matrix6d& H, const Vector6d& g, const Matrix6d& basis, int first, double L) {
  const Vector6d s = scaleOf(L);
  const int n = 6 - first;
  if (n <= 0) return Vector6d::Zero();
  const Eigen::MatrixXd P = basis.rightCols(n);
  const Matrix6d Hs = s.asDiagonal() * H * s.asDiagonal();
  const Eigen::MatrixXd Hp = P.transpose() * Hs * P;
  const Eigen::VectorXd y = Hp.ldlt().solve(-(P.transpose() * (s.asDiagonal() * g)));
  return s.asDiagonal() * (P * y);
}

LinearSystem6 icpSystem(const Eigen::Matrix3Xf& source, const Target3D& target, const Eigen::Isometry3d& T,
                        double max_dist_m, const std::string& kernel_name, double kernel_scale_m,
                        double point_weight, bool collect_pairs) {
  const odometry::RobustKernel kernel{odometry::kernelFromString(kernel_name), kernel_scale_m};
  const Eigen::Matrix3d R = T.rotation();
  const Eigen::Matrix3f Rf = R.cast<float>();
  const Eigen::Vector3f tf = T.translation().cast<float>();
  LinearSystem6 sys;
  if (collect_pairs) sys.plane_list.reserve(std::size_t(source.cols()));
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
      if (collect_pairs) {
        const Eigen::Vector3f m = Rf.transpose() * nb->normal;
        const float pn = source.col(i).norm();
        sys.plane_list.push_back({m, pn > 1e-3f ? Eigen::Vector3f(source.col(i).cross(m) / pn) : Eigen::Vector3f::Zero(),
                                  float(w)});
      }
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
  const bool loc = p.degeneracy_min_support > 0;
  const detail::LinearSystem6 sys =
      detail::icpSystem(source.xyz, target, T, p.inlier_distance_m, "none", 1.0, 1.0, loc);
  q.overlap = double(sys.pairs) / double(source.size());
  if (sys.pairs == 0) return q;
  q.fitness_m = std::sqrt(sys.sum2_residual / double(sys.pairs));
  const Matrix6d& Hg = sys.plane_pairs >= 6 ? sys.H_plane : sys.H;
  const double dof = std::max(1.0, double(sys.plane_pairs) - 6.0);
  const double sigma2 = std::max(sys.sum2_plane / dof, p.min_residual_sigma_m * p.min_residual_sigma_m);
  q.information = Hg / sigma2;
  const double L = detail::rmsRadius(source.xyz);
  q.scale_radius_m = L;
  if (loc) {
    const detail::Localizability l = detail::localizability(sys.plane_list, p.degeneracy_alignment, p.degeneracy_min_support);
    q.degenerate_dims = l.degenerate_dims;
    q.degenerate_basis.setZero();
    q.degenerate_basis.leftCols(l.degenerate_dims) = l.basis.leftCols(l.degenerate_dims);
    q.localizability = l.support;
    q.localizability_axes = l.axes;
  } else {
    const detail::Step6 probe = detail::solveStep(sys.H, sys.g, Hg, L, p.degeneracy_eigen_ratio);
    q.degenerate_dims = probe.degenerate_dims;
    q.degenerate_basis = probe.basis;
  }
  q.degenerate = q.degenerate_dims > 0;
  // The information along what was measured only: P Is P in the scaled tangent, P = I - U U^T.
  Vector6d s;
  s << 1, 1, 1, Eigen::Vector3d::Constant(1.0 / std::max(L, 1e-3));
  const Eigen::MatrixXd U = q.degenerate_basis.leftCols(q.degenerate_dims);
  const Matrix6d P = Matrix6d::Identity() - U * U.transpose();
  const Matrix6d Is = s.asDiagonal() * q.information * s.asDiagonal();
  const Matrix6d Io = s.cwiseInverse().asDiagonal() * (P * Is * P) * s.cwiseInverse().asDiagonal();
  q.information_observable = 0.5 * (Io + Io.transpose());
  q.termination.clear();
  return q;
}

}  // namespace slamnav::odometry3d
