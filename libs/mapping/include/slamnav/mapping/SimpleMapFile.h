// ".simplemap": MRPT's keyframe map (CSimpleMap of pose + sensory frame with
// the scan), which robot-map-gui opens and MRPT can rebuild any map from.
#pragma once

#include <string>
#include <vector>

#include "slamnav/mapping/PosedScan.h"

namespace slamnav::mapping {

/// Written atomically; each keyframe gets the scan at T_map_base.
void writeSimpleMap(const std::string& path, const std::vector<PosedScan>& keyframes);

/// The keyframes that hold a 2D scan; common::InputError naming the file
/// when it cannot be read.
std::vector<PosedScan> readSimpleMap(const std::string& path);

}  // namespace slamnav::mapping
