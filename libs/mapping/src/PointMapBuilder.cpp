#include "slamnav/mapping/PointMapBuilder.h"

#include <cassert>
#include <mrpt/maps/CSimplePointsMap.h>
#include <mrpt/obs/CObservation2DRangeScan.h>

#include "MrptConversions.h"

namespace slamnav::mapping {

std::shared_ptr<mrpt::maps::CSimplePointsMap> buildPointMap(const std::vector<PosedScan>& scans,
                                                            const PointMapParams& params) {
  auto points = std::make_shared<mrpt::maps::CSimplePointsMap>();
  auto& ins = points->insertionOptions;
  ins.minDistBetweenLaserPoints = float(params.min_point_spacing_m);
  ins.also_interpolate = params.interpolate_gaps;
  ins.maxDistForInterpolatePoints = float(params.max_interpolation_gap_m);
  ins.fuseWithExisting = false;  // O(n log n) per scan; the grid does the fusion
  ins.isPlanarMap = true;
  for (const auto& s : scans) {
    assert(s.scan);
    points->insertObservation(*s.scan, detail::toMrpt3D(s.T_map_base));
  }
  return points;
}

}  // namespace slamnav::mapping
