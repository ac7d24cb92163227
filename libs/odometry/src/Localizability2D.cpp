#include "slamnav/odometry/Localizability2D.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <vector>

namespace slamnav::odometry {

Localizability2D localizability2D(const Points2& source, const MatchTarget& target, const common::Pose2& T,
                                  double max_distance_m, double alignment, double min_support) {
  Localizability2D out;
  const Eigen::Matrix2d R = T.rotation(), Rt = R.transpose();
  const Eigen::Vector2d t = T.translation();
  struct Pair {
    Eigen::Vector2d n;  // source frame
    double moment;      // (p x n) / |p|
  };
  std::vector<Pair> pairs;
  pairs.reserve(source.size());
  Eigen::Matrix2d Ht = Eigen::Matrix2d::Zero();
  for (const auto& p : source) {
    const auto nb = target.nearest(R * p + t, max_distance_m);
    if (!nb || !target.hasNormal(nb->index)) continue;
    const Eigen::Vector2d n = Rt * target.normal(nb->index);
    const double r = p.norm();
    pairs.push_back({n, r > 1e-6 ? (p.x() * n.y() - p.y() * n.x()) / r : 0.0});
    Ht += n * n.transpose();
  }
  out.line_pairs = pairs.size();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(Ht);
  out.axes = es.eigenvectors();  // ascending eigenvalues: weakest first
  for (const Pair& q : pairs) {
    if (std::abs(q.n.dot(out.axes.col(0))) >= alignment) out.support(0) += 1;
    if (std::abs(q.n.dot(out.axes.col(1))) >= alignment) out.support(1) += 1;
    if (std::abs(q.moment) >= alignment) out.support(2) += 1;
  }
  for (int a = 0; a < 3; ++a) {
    if (out.support(a) >= min_support) continue;
    Eigen::Vector3d col = Eigen::Vector3d::UnitZ();
    if (a < 2) col << out.axes(0, a), out.axes(1, a), 0.0;
    out.basis.col(out.degenerate_dims++) = col;
  }
  return out;
}

}  // namespace slamnav::odometry
