// Conversions between our OccupancyGrid and MRPT's COccupancyGridMap2D
// (MRPT headers stay in MrptGridAdapter.cpp).
#pragma once

#include "slamnav/planning/OccupancyGrid.h"

namespace mrpt::maps {
class COccupancyGridMap2D;
}

namespace slamnav::planning {

/// MRPT stores occupancy probabilities; p in (0.45, 0.55) becomes unknown
/// (MRPT's unobserved cells sit at exactly 0.5), the rest round to percent.
OccupancyGrid fromMrpt(const mrpt::maps::COccupancyGridMap2D& map);

/// Unknown cells become p = 0.5.
void toMrpt(const OccupancyGrid& grid, mrpt::maps::COccupancyGridMap2D& out);

}  // namespace slamnav::planning
