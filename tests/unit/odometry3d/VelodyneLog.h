// Test/bench helper: the sweeps of an MRPT rawlog's CObservationVelodyneScan
// observations as Cloud3 (sensor frame, per-point time from MRPT's firing-time
// model, ring = laser id), with the sensor pose on the vehicle.
#pragma once

#include <string>
#include <vector>

#include "slamnav/odometry3d/Cloud3.h"

namespace slamnav::odometry3d::test {

struct VelodyneSweep {
  Cloud3 cloud;                       ///< sensor frame, stamp_s = the observation's stamp
  Eigen::Isometry3d T_base_sensor = Eigen::Isometry3d::Identity();
};

/// Reads up to max_sweeps sweeps; throws std::runtime_error naming the file when it cannot be read.
std::vector<VelodyneSweep> readVelodyneSweeps(const std::string& path, std::size_t max_sweeps = 1000000);

}  // namespace slamnav::odometry3d::test
