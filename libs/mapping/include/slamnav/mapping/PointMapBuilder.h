// Point-cloud map (MRPT CSimplePointsMap) of all scan endpoints in the map frame.
#pragma once

#include <memory>
#include <vector>

#include "slamnav/mapping/PointMapParams.h"
#include "slamnav/mapping/PosedScan.h"

namespace mrpt::maps {
class CSimplePointsMap;
}

namespace slamnav::mapping {

std::shared_ptr<mrpt::maps::CSimplePointsMap> buildPointMap(const std::vector<PosedScan>& scans,
                                                            const PointMapParams& params);

}  // namespace slamnav::mapping
