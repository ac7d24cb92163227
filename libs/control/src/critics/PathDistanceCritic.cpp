#include "slamnav/control/critics/PathDistanceCritic.h"

#include <algorithm>
#include <limits>

#include "slamnav/control/critics/GoalDistanceCritic.h"
#include "slamnav/planning/Footprint.h"

namespace slamnav::control {

void PathDistanceCritic::prepare(const CriticContext& ctx) {
  const std::size_t end = carrotIndex(ctx.path_map, ctx.closest_index, criticHorizonM(ctx.dwa, lookahead_m_));
  local_.assign(ctx.path_map.begin() + ctx.closest_index, ctx.path_map.begin() + end + 1);
}

double PathDistanceCritic::offset(const Eigen::Vector2d& p) const {
  double best = local_.size() == 1 ? (p - local_[0]).norm() : std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < local_.size(); ++i)
    best = std::min(best, planning::distanceToSegment(p, local_[i], local_[i + 1]));
  return best;
}

double PathDistanceCritic::score(const Trajectory& t) const {
  // The end and the middle: with the stretch reaching as far as a fast rollout
  // does, the end alone let arcs cut a corner into its obstacle (office_corridors
  // stuck at the box's corner); the middle is where such an arc leaves the path.
  const double d_end = offset(t.poses.back().translation());
  return std::max(d_end, offset(t.poses[t.poses.size() / 2].translation())) / scale_m_;
}

}  // namespace slamnav::control
