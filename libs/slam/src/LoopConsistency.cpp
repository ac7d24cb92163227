#include "slamnav/slam/LoopConsistency.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <cmath>
#include <cstdlib>

namespace slamnav::slam {

using common::Pose2;

namespace {
double wrap(double a) { return std::atan2(std::sin(a), std::cos(a)); }
std::size_t gap(std::size_t a, std::size_t b) { return a > b ? a - b : b - a; }
}  // namespace

double pairwiseCycleChi2(const LoopEdge2& L, const LoopEdge2& M, const std::vector<Pose2>& T) {
  const Pose2 A = common::between(T.at(L.from), T.at(M.from));  // L.from -> M.from, estimate
  const Pose2 B = common::between(T.at(M.to), T.at(L.to));      // M.to -> L.to, estimate
  const Pose2 pred = A * M.T_from_to * B;                        // L's measurement as M predicts it
  const Eigen::Vector3d e(pred.x - L.T_from_to.x, pred.y - L.T_from_to.y, wrap(pred.yaw - L.T_from_to.yaw));
  // pred = A z_M B: z_M's translation noise enters rotated by A, its yaw noise swings B's lever.
  const Eigen::Matrix2d RA = A.rotation(), RAz = RA * M.T_from_to.rotation();
  Eigen::Matrix3d G = Eigen::Matrix3d::Identity();
  G.topLeftCorner<2, 2>() = RA;
  G.topRightCorner<2, 1>() = RAz * Eigen::Vector2d(-B.y, B.x);
  const Eigen::Matrix3d cov = L.information.inverse() + G * M.information.inverse() * G.transpose();
  return e.dot(cov.ldlt().solve(e));
}

LoopSupport loopSupport(const LoopEdge2& L, const std::vector<LoopEdge2>& others, const std::vector<Pose2>& T,
                        std::size_t window_kf, double max_cycle_chi2) {
  LoopSupport s;
  for (const LoopEdge2& M : others) {
    if (M.from == L.from && M.to == L.to && M.T_from_to.x == L.T_from_to.x && M.T_from_to.y == L.T_from_to.y &&
        M.T_from_to.yaw == L.T_from_to.yaw)
      continue;
    if (gap(M.from, L.from) > window_kf || gap(M.to, L.to) > window_kf) continue;
    if (pairwiseCycleChi2(L, M, T) <= max_cycle_chi2)
      ++s.consistent;
    else
      ++s.inconsistent;
  }
  return s;
}

}  // namespace slamnav::slam
