// ".3Dscene" for MRPT's SceneViewer3D: the grid map, the point map and the
// trajectory as a line, as named objects "grid_map", "point_map", "trajectory".
#pragma once

#include <string>
#include <vector>

#include "slamnav/common/Pose2.h"

namespace mrpt::maps {
class COccupancyGridMap2D;
class CSimplePointsMap;
}  // namespace mrpt::maps

namespace slamnav::mapping {

/// Any of `grid` / `points` may be null; written atomically.
void writeScene(const std::string& path, const mrpt::maps::COccupancyGridMap2D* grid,
                const mrpt::maps::CSimplePointsMap* points, const std::vector<common::Pose2>& trajectory);

}  // namespace slamnav::mapping
