// The peer of the lio3d benchmark: frame-to-frame PCL odometry (NDT or ICP,
// tests/bench/odometry3d/PclOdometry) on the same rawlog, streamed the way
// `slamnav map` reads it: VLP-16 sweeps decoded by io::timedCloudInSensorFrame,
// put in the base frame, preprocessed with ini/lio-3d.ini's [preprocess3d]
// defaults; no IMU, no deskew (what a lidar-only f2f baseline has). PCL stays
// in PclOdometry.cpp.
#pragma once

#include <string>

#include "slamnav/eval/Trajectory.h"

namespace slamnav::bench {

struct PclBaselineResult {
  eval::Trajectory trajectory;  ///< T_odom_base per sweep
  std::size_t sweeps = 0, failed = 0;
  double seconds_mean = 0, seconds_p95 = 0;  ///< preprocessing + registration per sweep (CPU of this thread; decode excluded as in ours)
};

/// method: ndt | icp.
PclBaselineResult runPclBaseline(const std::string& rawlog, const std::string& method);

}  // namespace slamnav::bench
