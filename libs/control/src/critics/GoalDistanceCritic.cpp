#include "slamnav/control/critics/GoalDistanceCritic.h"

#include <algorithm>
#include <cmath>

namespace slamnav::control {

std::size_t carrotIndex(const std::vector<Eigen::Vector2d>& path, std::size_t from, double lookahead_m) {
  double s = 0;
  std::size_t i = from;
  while (i + 1 < path.size() && s < lookahead_m) s += (path[i + 1] - path[i]).norm(), ++i;
  return i;
}

void GoalDistanceCritic::prepare(const CriticContext& ctx) {
  carrot_ = ctx.path_map[carrotIndex(ctx.path_map, ctx.closest_index, lookahead_m_)];
  field_ = nullptr;
  if (grid_metric_ && ctx.goal_field) {
    robot_distance_m_ = ctx.goal_field->at(ctx.T_map_base.translation());
    if (std::isfinite(robot_distance_m_)) field_ = ctx.goal_field;  // else: off the field, straight line
  }
}

double GoalDistanceCritic::score(const Trajectory& t) const {
  // Near the goal the forward point would overshoot it: shrink it with the distance left.
  const common::Pose2& end = t.poses.back();
  if (field_) {
    const double d_end = field_->at(end.translation());
    const double ahead = std::isfinite(d_end) ? std::min(forward_m_, d_end) : forward_m_;
    const double d = field_->at(end * Eigen::Vector2d(ahead, 0.0));
    const double dd = std::isfinite(d) ? d : d_end;
    if (!std::isfinite(dd)) return 2.0;
    return std::clamp((dd - robot_distance_m_ + lookahead_m_) / lookahead_m_, 0.0, 2.0);
  }
  const double ahead = std::min(forward_m_, (carrot_ - end.translation()).norm());
  return ((end * Eigen::Vector2d(ahead, 0.0)) - carrot_).norm() / lookahead_m_;
}

}  // namespace slamnav::control
