// The IMU-rate check of a stream (seed 001 §5.1): an IMU slower than twice
// the lidar rate cannot bracket and deskew every sweep, so it is reported.
#pragma once

#include <string>
#include <vector>

#include "slamnav/io/StreamReport.h"

namespace slamnav::io {

struct ImuRateCheck {
  std::string imu_label, lidar_label;
  double imu_hz = 0, lidar_hz = 0;
  bool ok = true;       ///< imu_hz >= 2 * lidar_hz
  std::string message;  ///< "IMU 'imu' at 50.0 Hz is below 2x the lidar 'velodyne' rate (10.0 Hz)"; "" when ok
};

/// One check per (IMU label, lidar label) pair with measured rates (scans and
/// clouds are lidars); empty when the stream has no IMU or no lidar.
std::vector<ImuRateCheck> checkImuRates(const StreamReport& report);

}  // namespace slamnav::io
