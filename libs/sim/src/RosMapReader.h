// Reading occupancy grids from disk: ROS map_server YAML + image, or MRPT's
// serialised COccupancyGridMap2D (.gridmap, .gridmap.gz).
#pragma once

#include <mrpt/maps/COccupancyGridMap2D.h>

#include <string>

namespace slamnav::sim {

/// Throws common::InputError naming the file (and YAML key) on bad input.
mrpt::maps::COccupancyGridMap2D readGridFile(const std::string& path);

}  // namespace slamnav::sim
