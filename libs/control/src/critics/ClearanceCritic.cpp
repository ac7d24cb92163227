#include "slamnav/control/critics/ClearanceCritic.h"

#include <algorithm>

namespace slamnav::control {

double ClearanceCritic::score(const Trajectory& t) const {
  int worst = 0;
  for (const auto& T : t.poses) {
    const int c = costmap_->costAt(T.translation());
    if (c <= planning::cost::kMaxNonObstacle) worst = std::max(worst, c);  // unknown: no information
  }
  return worst / double(planning::cost::kMaxNonObstacle);
}

}  // namespace slamnav::control
