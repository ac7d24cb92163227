#include "slamnav/control/critics/GoalDistanceCritic.h"

#include <algorithm>

namespace slamnav::control {

std::size_t carrotIndex(const std::vector<Eigen::Vector2d>& path, std::size_t from, double lookahead_m) {
  double s = 0;
  std::size_t i = from;
  while (i + 1 < path.size() && s < lookahead_m) s += (path[i + 1] - path[i]).norm(), ++i;
  return i;
}

void GoalDistanceCritic::prepare(const CriticContext& ctx) {
  carrot_ = ctx.path_map[carrotIndex(ctx.path_map, ctx.closest_index, lookahead_m_)];
}

double GoalDistanceCritic::score(const Trajectory& t) const {
  // Near the goal the forward point would overshoot it: shrink it with the distance left.
  const common::Pose2& end = t.poses.back();
  const double ahead = std::min(forward_m_, (carrot_ - end.translation()).norm());
  return ((end * Eigen::Vector2d(ahead, 0.0)) - carrot_).norm() / lookahead_m_;
}

}  // namespace slamnav::control
