// CARMEN log lines (FLASER, RLASER, ROBOTLASER1, RAWLASER1-4, ODOM, IMU, PARAM) parsed into
// plain values. Pure: one line of text in, one record out. Our own reader
// because MRPT's carmen_log_parse_line loses the stamps (see MRPT-NOTES).
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "slamnav/common/Pose2.h"

namespace slamnav::io {

/// A known line type whose fields do not parse; what() says which field.
class CarmenSyntaxError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct CarmenLaser {
  std::string type;          ///< "FLASER" | "RLASER" | "ROBOTLASER1" | "RAWLASER1".."RAWLASER4"
  std::vector<float> ranges; ///< metres, as written (NaN/inf kept; the converter filters)
  // Only ROBOTLASER1 and RAWLASERn carry their geometry:
  std::optional<double> start_angle_rad, fov_rad, resolution_rad, max_range_m;
  bool has_poses = true;     ///< false for RAWLASERn (laser only)
  common::Pose2 laser_pose;  ///< pose of the laser in the log's world frame
  common::Pose2 robot_pose;  ///< odometry pose of the robot (odom_x odom_y odom_theta)
  double stamp_s = 0;        ///< ipc_timestamp: the field right after the poses
  std::string host;
  double logger_stamp_s = 0;
};

struct CarmenOdom {
  common::Pose2 pose;
  double tv_mps = 0, rv_radps = 0, accel_mps2 = 0;
  double stamp_s = 0;
  std::string host;
  double logger_stamp_s = 0;
};

/// IMU accX accY accZ q0 q1 q2 q3 magX magY magZ gyroX gyroY gyroZ ipc_timestamp host logger_timestamp
struct CarmenImu {
  double acc_mps2[3] = {0, 0, 0};
  double quat_wxyz[4] = {1, 0, 0, 0};  ///< q0 is the scalar part (Xsens convention)
  double mag[3] = {0, 0, 0};
  double gyro_radps[3] = {0, 0, 0};
  double stamp_s = 0;
  std::string host;
  double logger_stamp_s = 0;
};

struct CarmenParam {
  std::string name, value;
};

/// A line type this reader does not deliver (SYNC, TRUEPOS, NMEA..., SONAR, ...).
struct CarmenUnknown {
  std::string type;
};

/// Blank line or comment ('#').
struct CarmenBlank {};

using CarmenLine = std::variant<CarmenBlank, CarmenLaser, CarmenOdom, CarmenImu, CarmenParam, CarmenUnknown>;

/// Parse one line (without its newline). Throws CarmenSyntaxError for a
/// FLASER/RLASER/ROBOTLASER1/RAWLASERn/ODOM/IMU/PARAM line that does not parse.
CarmenLine parseCarmenLine(const std::string& line);

}  // namespace slamnav::io
