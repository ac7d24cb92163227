// Test/bench helper: the sweeps of an MRPT rawlog's 3D cloud observations as
// Cloud3 through libs/io (MeasurementStream + timedCloudInSensorFrame: our
// VLP-16 decoder, exact per-firing time, ring = laser id), with the sensor pose.
#pragma once

#include <string>
#include <vector>

#include "slamnav/odometry3d/Cloud3.h"

namespace slamnav::odometry3d::test {

struct VelodyneSweep {
  Cloud3 cloud;                       ///< sensor frame, stamp_s = the observation's stamp
  Eigen::Isometry3d T_base_sensor = Eigen::Isometry3d::Identity();
};

/// Reads up to max_sweeps sweeps; throws common::InputError naming the file when it cannot be read.
std::vector<VelodyneSweep> readVelodyneSweeps(const std::string& path, std::size_t max_sweeps = 1000000);

}  // namespace slamnav::odometry3d::test
