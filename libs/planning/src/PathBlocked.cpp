// Path validity against a costmap, exact cell traversal.
#include "slamnav/planning/PathBlocked.h"

#include "slamnav/planning/PathSmoother.h"

namespace slamnav::planning {

std::optional<std::size_t> firstBlockedSegment(const std::vector<Eigen::Vector2d>& path, const Costmap& costmap,
                                               std::size_t from_index, bool allow_unknown) {
  if (path.size() == 1 && from_index == 0)
    return segmentCost(path[0], path[0], costmap, 0.0, allow_unknown) < 0 ? std::optional<std::size_t>(0)
                                                                          : std::nullopt;
  for (std::size_t i = from_index; i + 1 < path.size(); ++i)
    if (segmentCost(path[i], path[i + 1], costmap, 0.0, allow_unknown) < 0) return i;
  return std::nullopt;
}

}  // namespace slamnav::planning
