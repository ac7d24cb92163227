// Writes what `slamnav map` produces for a 2D run into its output folder, each
// file atomically: trajectory.tum (every scan), keyframes.tum, graph.g2o,
// loop_closures.csv and the maps (grid, ROS png+yaml, simplemap, 3D scene).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "slamnav/mapping/MappingConfig.h"
#include "slamnav/slam/Slam2D.h"

namespace mrpt::obs {
class CObservation2DRangeScan;
}

namespace slamnav::slam {

struct Slam2DOutputFiles {
  std::vector<std::string> written;  ///< file names, in writing order
};

/// `keyframe_scans[k]` is the observation behind keyframe k (for the maps).
Slam2DOutputFiles writeSlam2DOutputs(const std::string& dir, const Slam2D& slam,
                                     const std::vector<std::shared_ptr<mrpt::obs::CObservation2DRangeScan>>& keyframe_scans,
                                     const mapping::MappingConfig& mapping);

/// loop_closures.csv text: every candidate with its scores and decision.
std::string formatLoopClosures(const std::vector<LoopRecord>& loops);
/// odometry.csv: per scan, registration, degeneracy and localizability support, pose, wheel increment,
/// gated (0: matched, 1: gated by [odometry] gate_*, refined at the end, 2: gated standing, follows the
/// last registered scan).
std::string formatScanRecords(const std::vector<ScanRecord>& scans);

}  // namespace slamnav::slam
