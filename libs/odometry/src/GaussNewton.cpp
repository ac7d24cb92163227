#include "GaussNewton.h"

#include <Eigen/Eigenvalues>
#include <cmath>

#include "slamnav/odometry/Localizability2D.h"
#include "slamnav/odometry/RobustKernel.h"
#include "slamnav/odometry/ScanMatcher.h"

namespace slamnav::odometry::detail {

Step solveStep(const LinearSystem& sys, double length_m, double eigen_ratio) {
  const Eigen::Vector3d s(1.0, 1.0, 1.0 / std::max(length_m, 1e-3));
  // Which directions the geometry constrains: from the line pairs when there
  // are any (point pairs also "constrain" a corridor by its sampling pattern).
  const Eigen::Matrix3d& Hg = sys.line_pairs >= 3 ? sys.H_line : sys.H;
  return solveObservableStep<3>(sys.H, sys.g, Hg, s, eigen_ratio);
}

double rmsRadius(const Points2& pts) {
  if (pts.empty()) return 1.0;
  double s = 0;
  for (const auto& p : pts) s += p.squaredNorm();
  return std::sqrt(s / double(pts.size()));
}

LinearSystem icpSystem(const Points2& source, const MatchTarget& target, const common::Pose2& T,
                       double max_dist_m, double kernel_scale_m, const MatcherParams& p, bool point_to_line,
                       NearestMemos* memo) {
  const RobustKernel kernel{kernelFromString(p.kernel), kernel_scale_m};
  const Eigen::Matrix2d R = T.rotation();
  const Eigen::Matrix2d Rt = R.transpose();
  const Eigen::Vector2d t = T.translation();
  if (memo && (memo->target_id != target.id() || memo->points.size() != source.size())) {
    memo->target_id = target.id();
    memo->points.assign(source.size(), NearestMemo{});
  }
  // Accumulated as scalars: Eigen's small products spill their temporaries to
  // the stack here (store-forwarding stalls). Each sum is Eigen's own formula,
  // term by term, (w J_ka) J_kb added in k order, so the system is the same
  // bit for bit (checked against the Eigen expressions on random inputs).
  double H[3][3] = {}, Hl[3][3] = {}, g[3] = {};
  double sum2_line = 0.0, sum2_point = 0.0;
  std::size_t pairs = 0, line_pairs = 0;
  for (std::size_t i = 0; i < source.size(); ++i) {
    const Eigen::Vector2d& ps = source[i];
    const Eigen::Vector2d pw = R * ps + t;  // = T * ps, one sin/cos per call
    const auto nb = memo ? target.nearest(pw, max_dist_m, memo->points[i]) : target.nearest(pw, max_dist_m);
    if (!nb) continue;
    const Eigen::Vector2d& q = target.points()[nb->index];
    // Body-frame residual Jacobian of r_b = R^T (T p - q): [I | perp(p)].
    const double J[2][3] = {{1.0, 0.0, -ps.y()}, {0.0, 1.0, ps.x()}};
    const Eigen::Vector2d rb = Rt * (pw - q);
    const Eigen::Vector2d n_target = target.normal(nb->index);  // one (lazy) look-up
    const bool has_normal = n_target.squaredNorm() > 0.5;        // = MatchTarget::hasNormal
    if (has_normal) {
      const Eigen::Vector2d n = Rt * n_target;
      double j[3];  // n^T J
      for (int c = 0; c < 3; ++c) j[c] = n.x() * J[0][c] + n.y() * J[1][c];
      const double r = n.dot(rb);
      const double w = kernel.weight(r);
      for (int a = 0; a < 3; ++a) {
        const double wa = w * j[a];
        for (int c = 0; c < 3; ++c) Hl[a][c] += wa * j[c];
      }
      sum2_line += r * r;
      ++line_pairs;
      if (point_to_line) {
        for (int a = 0; a < 3; ++a) {
          const double wa = w * j[a];
          for (int c = 0; c < 3; ++c) H[a][c] += wa * j[c];
          g[a] += wa * r;
        }
      }
    }
    // Point-to-point for the point-to-point matcher, and for target points
    // without a normal (corners, isolated returns), which carry information too.
    if (!point_to_line || !has_normal) {
      const double w = kernel.weight(rb.norm());
      for (int a = 0; a < 3; ++a) {
        const double w0 = w * J[0][a], w1 = w * J[1][a];
        for (int c = 0; c < 3; ++c) H[a][c] += w0 * J[0][c] + w1 * J[1][c];
        g[a] += w0 * rb.x() + w1 * rb.y();
      }
    }
    sum2_point += nb->distance2;
    ++pairs;
  }
  LinearSystem sys;
  for (int a = 0; a < 3; ++a) {
    for (int c = 0; c < 3; ++c) sys.H(a, c) = H[a][c], sys.H_line(a, c) = Hl[a][c];
    sys.g(a) = g[a];
  }
  sys.sum2_line = sum2_line, sys.sum2_point = sum2_point;
  sys.pairs = pairs, sys.line_pairs = line_pairs;
  return sys;
}

NearestMemos& threadMemo(const Points2& source, const MatchTarget& target) {
  struct Slot {
    const Eigen::Vector2d* source_data = nullptr;
    Eigen::Vector2d first = Eigen::Vector2d::Zero(), last = Eigen::Vector2d::Zero();
    NearestMemos memo;
  };
  thread_local Slot slot;
  const bool same = slot.memo.target_id == target.id() && slot.source_data == source.data() &&
                    slot.memo.points.size() == source.size() &&
                    (source.empty() || (slot.first == source.front() && slot.last == source.back()));
  if (!same) {
    slot.source_data = source.data();
    if (!source.empty()) slot.first = source.front(), slot.last = source.back();
    slot.memo.target_id = target.id();
    slot.memo.points.assign(source.size(), NearestMemo{});
  }
  return slot.memo;
}

common::Pose2 keepGuessAlong(const common::Pose2& guess, const common::Pose2& T, const Eigen::Matrix3d& basis,
                             int dims, double length_m) {
  const common::Pose2 d = common::between(guess, T);
  const double L = std::max(length_m, 1e-3);  // same scaling as solveStep
  Eigen::Vector3d ds(d.x, d.y, d.yaw * L);
  for (int i = 0; i < dims; ++i) ds -= basis.col(i) * basis.col(i).dot(ds);
  return guess * common::Pose2(ds.x(), ds.y(), ds.z() / L);
}

MatchResult finishMatch(const Points2& source, const MatchTarget& target, const common::Pose2& guess,
                        const GnOutcome& gn, const MatcherParams& p) {
  MatchResult r;
  r.T_target_source = gn.T;
  r.iterations = gn.iterations;
  AlignmentQuality q = evaluateAlignment(source, target, gn.T, p);
  if (q.degenerate_dims > 0) {
    // Whatever moved the pose along an unobservable direction (NDT's cell
    // aliasing in a corridor, say) is noise: keep the guess there.
    r.T_target_source = keepGuessAlong(guess, gn.T, q.degenerate_basis, q.degenerate_dims, rmsRadius(source));
    q = evaluateAlignment(source, target, r.T_target_source, p);
  }
  r.fitness_m = q.fitness_m;
  r.overlap = q.overlap;
  r.inliers = q.inliers;
  r.information = q.information;
  r.covariance = q.covariance;
  r.degenerate_dims = q.degenerate_dims;
  r.degenerate_basis = q.degenerate_basis;
  r.localizability = q.localizability;
  r.weak_axis = q.weak_axis;
  const common::Pose2 d = common::between(guess, r.T_target_source);
  if (gn.too_few_pairs)
    r.status = MatchStatus::TooFewCorrespondences;
  else if (std::hypot(d.x, d.y) > p.max_correction_m || std::abs(d.yaw) > p.max_correction_deg * M_PI / 180)
    r.status = MatchStatus::Diverged;
  else if (r.overlap < p.min_overlap)
    r.status = MatchStatus::LowOverlap;
  else if (r.fitness_m > p.max_fitness_m)
    r.status = MatchStatus::PoorFitness;
  else
    r.status = gn.converged ? MatchStatus::Converged : MatchStatus::MaxIterations;
  return r;
}

}  // namespace slamnav::odometry::detail

namespace slamnav::odometry {

AlignmentQuality evaluateAlignment(const Points2& source, const MatchTarget& target,
                                   const common::Pose2& T_target_source, const MatcherParams& p) {
  AlignmentQuality q;
  if (source.empty() || target.empty()) return q;
  MatcherParams plain = p;
  plain.kernel = "none";
  // The memo of the match that produced T, if any: its last iteration ran there.
  const detail::LinearSystem sys = detail::icpSystem(source, target, T_target_source, p.inlier_distance_m, 1.0, plain,
                                                     true, &detail::threadMemo(source, target));
  const std::size_t n_all = sys.pairs;
  q.inliers = n_all;
  q.overlap = double(n_all) / double(source.size());
  if (n_all == 0) return q;
  q.fitness_m = std::sqrt(sys.sum2_point / double(n_all));
  // Only the line pairs: point pairs at corners and isolated returns help the
  // fit but would overstate what a corridor constrains.
  const double dof = std::max(1.0, double(sys.line_pairs) - 3.0);
  const double sigma2 = std::max(sys.sum2_line / dof, p.min_residual_sigma_m * p.min_residual_sigma_m);
  q.information = sys.H_line / sigma2;
  const detail::Step probe = detail::solveStep(sys, detail::rmsRadius(source), p.degeneracy_eigen_ratio);
  q.degenerate_dims = probe.degenerate_dims;
  q.degenerate_basis = probe.basis;
  if (p.degeneracy_min_support > 0) {
    // Localizability adds what the eigenvalue ratio misses: a corridor whose
    // walls' noisy normals give the Hessian a fake share along its axis.
    const Localizability2D l = localizability2D(source, target, T_target_source, p.inlier_distance_m,
                                                p.degeneracy_alignment, p.degeneracy_min_support);
    q.localizability = l.support;
    q.weak_axis = l.axes.col(0);
    for (int i = 0; i < l.degenerate_dims; ++i) {
      Eigen::Vector3d b = l.basis.col(i);
      for (int j = 0; j < q.degenerate_dims; ++j) b -= q.degenerate_basis.col(j) * q.degenerate_basis.col(j).dot(b);
      if (b.norm() < 0.3 || q.degenerate_dims >= 3) continue;  // already degenerate there
      q.degenerate_basis.col(q.degenerate_dims++) = b.normalized();
    }
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(q.information);
  Eigen::Vector3d inv = Eigen::Vector3d::Zero();
  for (int i = 0; i < 3; ++i)
    if (es.eigenvalues()(i) > 1e-9 * std::max(1.0, es.eigenvalues()(2))) inv(i) = 1.0 / es.eigenvalues()(i);
  q.covariance = es.eigenvectors() * inv.asDiagonal() * es.eigenvectors().transpose();
  return q;
}

std::string toString(MatchStatus s) {
  switch (s) {
    case MatchStatus::Converged: return "converged";
    case MatchStatus::MaxIterations: return "max_iterations";
    case MatchStatus::TooFewPoints: return "too_few_points";
    case MatchStatus::TooFewCorrespondences: return "too_few_correspondences";
    case MatchStatus::Diverged: return "diverged";
    case MatchStatus::LowOverlap: return "low_overlap";
    case MatchStatus::PoorFitness: return "poor_fitness";
    case MatchStatus::RotationWindowExceeded: return "rotation_window_exceeded";
    case MatchStatus::NoCandidate: return "no_candidate";
  }
  return "?";
}

KernelType kernelFromString(const std::string& name) {
  if (name == "none") return KernelType::None;
  if (name == "huber") return KernelType::Huber;
  if (name == "cauchy") return KernelType::Cauchy;
  if (name == "geman_mcclure") return KernelType::GemanMcClure;
  if (name == "tukey") return KernelType::Tukey;
  throw std::invalid_argument("unknown robust kernel '" + name + "'");
}

}  // namespace slamnav::odometry
