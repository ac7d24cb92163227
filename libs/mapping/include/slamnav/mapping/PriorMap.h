// Prior maps for navigation and localisation: ".gridmap" / ".gridmap.gz"
// (MRPT) or a ROS map_server ".yaml" (with its image).
#pragma once

#include <memory>
#include <string>

namespace mrpt::maps {
class COccupancyGridMap2D;
}

namespace slamnav::mapping {

/// Dispatches on the extension; common::InputError naming the file (and the
/// YAML key) on any problem, including an unknown extension.
std::shared_ptr<mrpt::maps::COccupancyGridMap2D> loadPriorMap(const std::string& path);

}  // namespace slamnav::mapping
