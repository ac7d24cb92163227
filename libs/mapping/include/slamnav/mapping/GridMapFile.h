// MRPT's own grid map file: a serialised COccupancyGridMap2D, gzipped
// (".gridmap.gz"; GridmapNavSimul and MRPT's navigation demos open it).
#pragma once

#include <memory>
#include <string>

namespace mrpt::maps {
class COccupancyGridMap2D;
}

namespace slamnav::mapping {

/// Written atomically (temporary file, then rename).
void writeGridMapFile(const std::string& path, const mrpt::maps::COccupancyGridMap2D& grid);

/// Reads ".gridmap" (plain) or ".gridmap.gz"; common::InputError naming the
/// file when it cannot be opened or does not hold a COccupancyGridMap2D.
std::shared_ptr<mrpt::maps::COccupancyGridMap2D> readGridMapFile(const std::string& path);

}  // namespace slamnav::mapping
