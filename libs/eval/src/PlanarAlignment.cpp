#include "slamnav/eval/PlanarAlignment.h"

#include <cassert>
#include <cmath>

namespace slamnav::eval {

std::optional<common::Pose2> alignPlanar(const std::vector<Eigen::Vector2d>& src,
                                         const std::vector<Eigen::Vector2d>& dst) {
  assert(src.size() == dst.size());
  const std::size_t n = src.size();
  if (n < 2) return std::nullopt;
  Eigen::Vector2d mean_src = Eigen::Vector2d::Zero(), mean_dst = Eigen::Vector2d::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    mean_src += src[i];
    mean_dst += dst[i];
  }
  mean_src /= double(n);
  mean_dst /= double(n);
  // Maximise sum q'^T R(theta) p' = cos(theta) * sum(p'.q') + sin(theta) * sum(p' x q').
  double dot = 0, cross = 0, spread = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d p = src[i] - mean_src, q = dst[i] - mean_dst;
    dot += p.dot(q);
    cross += p.x() * q.y() - p.y() * q.x();
    spread += p.squaredNorm();
  }
  if (spread < 1e-18) return std::nullopt;
  const double theta = std::atan2(cross, dot);
  const common::Pose2 rotation_only(0, 0, theta);
  const Eigen::Vector2d t = mean_dst - rotation_only.rotation() * mean_src;
  return common::Pose2(t.x(), t.y(), theta);
}

}  // namespace slamnav::eval
