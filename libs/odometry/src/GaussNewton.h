// Internal: the SE(2) Gauss-Newton loop shared by the ICP and NDT matchers,
// with degeneracy-aware steps (solution remapping: Zhang, Kaess & Singh,
// "On degeneracy of optimization-based state estimation problems", ICRA 2016).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "slamnav/common/Pose2.h"
#include "slamnav/odometry/MatchResult.h"
#include "slamnav/odometry/MatchTarget.h"
#include "slamnav/odometry/MatcherParams.h"
#include "slamnav/odometry/ObservableStep.h"

namespace slamnav::odometry::detail {

/// Normal equations H d = -g for a right perturbation T * exp(d), d = (x, y, yaw).
struct LinearSystem {
  Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
  Eigen::Vector3d g = Eigen::Vector3d::Zero();
  std::size_t pairs = 0;
  /// Point-to-line part alone (target points with normals): what the geometry
  /// constrains, used to find degenerate directions.
  Eigen::Matrix3d H_line = Eigen::Matrix3d::Zero();
  std::size_t line_pairs = 0;
  double sum2_line = 0.0;   ///< unweighted squared point-to-line residuals of the line pairs
  double sum2_point = 0.0;  ///< squared nearest-neighbour distances of all pairs
};

using Step = ObservableStep<3>;

/// Solve in coordinates scaled by diag(1, 1, length_m) so that eigenvalues
/// compare translation and rotation fairly; directions whose eigenvalue is
/// below eigen_ratio * largest get no update (they stay at the guess).
Step solveStep(const LinearSystem& sys, double length_m, double eigen_ratio);

/// Root-mean-square norm of the points (the lever arm of a rotation).
double rmsRadius(const Points2& pts);

/// Right-perturbation Jacobian row block helper: perpendicular of p.
inline Eigen::Vector2d perp(const Eigen::Vector2d& p) { return {-p.y(), p.x()}; }

/// A weighted point-to-line (or point-to-point when no normal) system at T.
/// With `memo` (reset when it was for another target or source size) the
/// nearest-neighbour searches of earlier calls are reused where they prove
/// the answer: the same system, bit for bit.
LinearSystem icpSystem(const Points2& source, const MatchTarget& target, const common::Pose2& T,
                       double max_dist_m, double kernel_scale_m, const MatcherParams& p, bool point_to_line,
                       NearestMemos* memo = nullptr);

/// This thread's nearest-neighbour memo for matching `source` against
/// `target`: the last one's when it was for the same target and source (a
/// fine stage after a coarse one, the alignment check after the iterations),
/// else a fresh one. Any memo of the same target gives exact answers; the
/// source only decides whether the old entries are likely to help.
NearestMemos& threadMemo(const Points2& source, const MatchTarget& target);

struct GnOutcome {
  common::Pose2 T;
  int iterations = 0;
  bool converged = false;
  bool too_few_pairs = false;
};

/// Iterate build -> solve -> update until the step is tiny or the budget is spent.
template <class BuildSystem>
GnOutcome runGaussNewton(const common::Pose2& guess, const MatcherParams& p, double length_m, BuildSystem&& build) {
  GnOutcome out{guess};
  for (int it = 0; it < p.max_iterations; ++it) {
    out.iterations = it + 1;
    const LinearSystem sys = build(out.T);
    if (sys.pairs < static_cast<std::size_t>(p.min_correspondences)) {
      out.too_few_pairs = true;
      return out;
    }
    const Step step = solveStep(sys, length_m, p.degeneracy_eigen_ratio);
    out.T = out.T * common::Pose2(step.delta.x(), step.delta.y(), step.delta.z());
    if (step.delta.head<2>().norm() < p.convergence_translation_m &&
        std::abs(step.delta.z()) < p.convergence_rotation_rad) {
      out.converged = true;
      return out;
    }
  }
  return out;
}

/// T with its offset from `guess` removed along the (scaled) degenerate directions.
common::Pose2 keepGuessAlong(const common::Pose2& guess, const common::Pose2& T, const Eigen::Matrix3d& basis,
                             int dims, double length_m);

/// Quality, gates and termination reason for a finished optimisation.
MatchResult finishMatch(const Points2& source, const MatchTarget& target, const common::Pose2& guess,
                        const GnOutcome& gn, const MatcherParams& p);

}  // namespace slamnav::odometry::detail
