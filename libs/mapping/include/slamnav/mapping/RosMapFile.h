// ROS map_server maps: an 8-bit PNG (row 0 = the top = the largest y; 0 =
// occupied, 254 = free, 205 = unknown) and a YAML file with image,
// resolution, origin [x, y, yaw] of the lower-left pixel, negate,
// occupied_thresh and free_thresh.
#pragma once

#include <memory>
#include <string>

#include "slamnav/mapping/GridMapParams.h"

namespace mrpt::maps {
class COccupancyGridMap2D;
}

namespace slamnav::mapping {

/// Writes `yaml_path` and the PNG beside it (same name, ".png"), atomically.
/// Returns the PNG path.
std::string writeRosMap(const std::string& yaml_path, const mrpt::maps::COccupancyGridMap2D& grid,
                        const OccupancyThresholds& thresholds = {});

/// Reads a map_server YAML and its image (trinary or scale mode, negate 0/1).
/// common::InputError names the file and the YAML key at fault.
std::shared_ptr<mrpt::maps::COccupancyGridMap2D> readRosMap(const std::string& yaml_path);

}  // namespace slamnav::mapping
