// Write an OccupancyGrid as a ROS map_server map (PNG + YAML), which Nav2,
// slam_toolbox and MRPT's loadFromBitmapFile all read.
#pragma once

#include <string>

#include "slamnav/planning/OccupancyGrid.h"

namespace slamnav::bench {

/// Writes base_path + ".png" and base_path + ".yaml" (trinary: 0 black, 254 white, 205 unknown).
void writeRosMap(const planning::OccupancyGrid& grid, const std::string& base_path);

}  // namespace slamnav::bench
