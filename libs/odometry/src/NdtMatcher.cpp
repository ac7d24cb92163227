#include "slamnav/odometry/NdtMatcher.h"

#include <cmath>

#include "GaussNewton.h"

namespace slamnav::odometry {

namespace {
// NDT score terms of one point: the (up to) four cells whose centres surround it.
void addNdtTerms(const NdtGrid& grid, const Eigen::Vector2d& ps, const Eigen::Vector2d& pw, const Eigen::Matrix2d& R,
                 detail::LinearSystem& sys) {
  const double c = grid.cellSize();
  const auto ix0 = static_cast<std::int32_t>(std::floor(pw.x() / c - 0.5));
  const auto iy0 = static_cast<std::int32_t>(std::floor(pw.y() / c - 0.5));
  Eigen::Matrix<double, 2, 3> Jw;  // d(T p)/d(right perturbation), world frame
  Jw.leftCols<2>() = R;
  Jw.col(2) = R * detail::perp(ps);
  bool any = false;
  for (int dx = 0; dx < 2; ++dx)
    for (int dy = 0; dy < 2; ++dy) {
      const NdtGrid::Cell* cell = grid.cell(ix0 + dx, iy0 + dy);
      if (!cell) continue;
      const Eigen::Vector2d d = pw - cell->mean;
      const Eigen::Vector2d Cd = cell->information * d;
      const double m = d.dot(Cd);
      if (m > 36.0) continue;  // beyond 6 sigma: no pull, avoids underflow noise
      const double w = std::exp(-0.5 * m);
      sys.H += w * Jw.transpose() * cell->information * Jw;
      sys.g += w * Jw.transpose() * Cd;
      any = true;
    }
  if (any) ++sys.pairs;
}
}  // namespace

MatchResult NdtMatcher::match(const Points2& source, const MatchTarget& target, const common::Pose2& guess,
                              double /*max_correspondence_m*/) const {
  const NdtGrid* grid = target.size() >= 3 ? &target.ndtGrid(cell_m_) : nullptr;
  if (source.size() < 3 || !grid || grid->size() == 0) {
    MatchResult r;
    r.T_target_source = guess;
    r.status = MatchStatus::TooFewPoints;
    return r;
  }
  // Coarse to fine (twice the cell, then the cell): the coarse grid's wider
  // Gaussians enlarge the basin, the fine one sets the accuracy.
  const double lever_m = detail::rmsRadius(source);
  detail::GnOutcome gn{guess};
  int iterations = 0;
  for (const double cell_m : {2.0 * cell_m_, cell_m_}) {
    const NdtGrid& g = target.ndtGrid(cell_m);
    gn = detail::runGaussNewton(gn.T, params_, lever_m, [&](const common::Pose2& T) {
      detail::LinearSystem sys;
      const Eigen::Matrix2d R = T.rotation();
      for (const auto& ps : source) addNdtTerms(g, ps, T * ps, R, sys);
      return sys;
    });
    iterations += gn.iterations;
    if (gn.too_few_pairs) break;
  }
  gn.iterations = iterations;
  return detail::finishMatch(source, target, guess, gn, params_);
}

}  // namespace slamnav::odometry
