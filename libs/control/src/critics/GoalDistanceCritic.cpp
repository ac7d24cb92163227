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
  // Progress up to what the fastest rollout (plus the forward point) makes
  // keeps its gradient: the clamp at 0 no longer flattens every speed above lookahead / sim_time.
  reach_m_ = criticHorizonM(ctx.dwa, lookahead_m_ - forward_m_) + forward_m_;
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
    const double worst = reach_m_ / lookahead_m_ + 1.0;  // 2 when the reach is the lookahead
    if (!std::isfinite(dd)) return worst;
    return std::clamp((dd - robot_distance_m_ + reach_m_) / lookahead_m_, 0.0, worst);
  }
  const double ahead = std::min(forward_m_, (carrot_ - end.translation()).norm());
  return ((end * Eigen::Vector2d(ahead, 0.0)) - carrot_).norm() / lookahead_m_;
}

}  // namespace slamnav::control
