// How well a grid agrees with the scans it was built from: the fraction of
// beam endpoints in occupied cells and of mid-beam points in free cells. A
// self-consistency diagnostic needing no ground truth: misaligned scans blur
// walls and lower it (ACES, 200 scans: 82 % of endpoints on occupied cells at
// the ground-truth poses, 73 % at drifting odometry), though each scan always
// supports its own endpoints, so it is a weak grade on its own.
#pragma once

#include <cstddef>
#include <vector>

#include "slamnav/mapping/PosedScan.h"

namespace mrpt::maps {
class COccupancyGridMap2D;
}

namespace slamnav::mapping {

struct ScanAgreementParams {
  std::size_t beam_stride = 1;  ///< use every n-th beam
  double max_range_m = 25.0;    ///< longer beams are skipped
};

struct ScanAgreement {
  std::size_t beams = 0;
  double endpoint_occupied = 0;       ///< endpoint cell has p(occupied) > 0.5
  double endpoint_near_occupied = 0;  ///< ... or one of its 8 neighbours has
  double midbeam_free = 0;            ///< the cell at half range has p(free) > 0.5
};

ScanAgreement scanAgreement(const mrpt::maps::COccupancyGridMap2D& grid, const std::vector<PosedScan>& scans,
                            const ScanAgreementParams& params = {});

}  // namespace slamnav::mapping
