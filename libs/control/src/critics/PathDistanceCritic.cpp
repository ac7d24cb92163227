#include "slamnav/control/critics/PathDistanceCritic.h"

#include <limits>

#include "slamnav/control/critics/GoalDistanceCritic.h"
#include "slamnav/planning/Footprint.h"

namespace slamnav::control {

void PathDistanceCritic::prepare(const CriticContext& ctx) {
  const std::size_t end = carrotIndex(ctx.path_map, ctx.closest_index, lookahead_m_);
  local_.assign(ctx.path_map.begin() + ctx.closest_index, ctx.path_map.begin() + end + 1);
}

double PathDistanceCritic::score(const Trajectory& t) const {
  const Eigen::Vector2d p = t.poses.back().translation();
  double best = local_.size() == 1 ? (p - local_[0]).norm() : std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < local_.size(); ++i)
    best = std::min(best, planning::distanceToSegment(p, local_[i], local_[i + 1]));
  return best / scale_m_;
}

}  // namespace slamnav::control
