// Test helper: the simulator's VLP-16 sweeps decoded by libs/io (MRPT's
// built-in VLP-16 geometry) into base-frame clouds with per-point time, not deskewed.
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "slamnav/odometry3d/Cloud3.h"
#include "slamnav/sim3d/Trajectory.h"
#include "slamnav/sim3d/Vlp16.h"

namespace slamnav::sim3d::test {

/// One sweep's packets decoded (ranges min_range_m..max_range_m) and moved into the base frame.
odometry3d::Cloud3 decodeToBase(const Vlp16Sweep& sw, const Eigen::Isometry3d& T_base_lidar, double min_range_m,
                                double max_range_m);

/// Sweeps first .. first + count - 1 of a scenarios/ file, cast in its world and decoded.
struct CastSweeps {
  Trajectory traj;
  std::vector<odometry3d::Cloud3> raw;          ///< base frame, per-point time, not deskewed
  std::vector<Eigen::Isometry3d> T_world_base;  ///< truth at each sweep stamp
};
CastSweeps castScenarioSweeps(const std::string& scenario_file, std::size_t first, std::size_t count);

}  // namespace slamnav::sim3d::test
