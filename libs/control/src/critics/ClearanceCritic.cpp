#include "slamnav/control/critics/ClearanceCritic.h"

#include <algorithm>

namespace slamnav::control {

void ClearanceCritic::prepare(const CriticContext& ctx) {
  costmap_ = &ctx.costmap;
  const Eigen::Vector2d goal = ctx.path_map.back();
  const double reach_m = ctx.dwa.max_v_mps * ctx.dwa.sim_time_s;
  const int c = ctx.costmap.costAt(goal);
  accepted_cost_ = ((goal - ctx.T_map_base.translation()).norm() <= reach_m && c <= planning::cost::kMaxNonObstacle) ? c : 0;
}

double ClearanceCritic::score(const Trajectory& t) const {
  int worst = 0;
  for (const auto& T : t.poses) {
    const int c = costmap_->costAt(T.translation());
    if (c <= planning::cost::kMaxNonObstacle) worst = std::max(worst, c);  // unknown: no information
  }
  return std::max(0, worst - accepted_cost_) / double(planning::cost::kMaxNonObstacle);
}

}  // namespace slamnav::control
