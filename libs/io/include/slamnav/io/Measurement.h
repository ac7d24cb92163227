// One typed, stamped sensor measurement as delivered by MeasurementStream:
// the MRPT observation plus what every consumer needs without downcasting.
#pragma once

#include <Eigen/Geometry>
#include <cstddef>
#include <memory>
#include <optional>
#include <string>

#include "slamnav/common/Pose2.h"

namespace mrpt::obs {
class CObservation;
}

namespace slamnav::io {

enum class SensorKind { Scan2D, Cloud3D, Imu, WheelOdometry, Gnss, Other };

/// "scan2d", "cloud3d", "imu", "odometry", "gnss", "other".
const char* sensorKindName(SensorKind kind);

struct Measurement {
  SensorKind kind = SensorKind::Other;
  /// Sensor label (CARMEN: "FLASER"/"RLASER"/"ROBOTLASER1"/"ODOM"; rawlog: the
  /// observation's sensorLabel, or its class name when the label is empty;
  /// CActionRobotMovement2D becomes "ODOM").
  std::string label;
  /// Seconds (UNIX epoch when the log carries it; CARMEN: the ipc_timestamp).
  double stamp_s = 0;
  /// Index of the source record: rawlog object index (0-based) or CARMEN line (1-based).
  std::size_t record = 0;
  /// Pose of the sensor on the robot (after INI overrides); equals the MRPT
  /// observation's sensor pose. For CARMEN scans it includes the yaw that
  /// centres CARMEN's asymmetric rays on MRPT's symmetric scan (-0.5 deg for
  /// 180 beams at 1 deg, see CarmenGeometry.h): use it with getScanAngle().
  Eigen::Isometry3d T_base_sensor = Eigen::Isometry3d::Identity();
  /// Always set: CObservation2DRangeScan, CObservationOdometry, CObservationIMU, ...
  std::shared_ptr<mrpt::obs::CObservation> obs;
  /// Odometry pose of the base at this stamp when the source carries it
  /// (CARMEN FLASER/ODOM, accumulated CActionRobotMovement2D, CObservationOdometry).
  std::optional<common::Pose2> odometry;
};

}  // namespace slamnav::io
