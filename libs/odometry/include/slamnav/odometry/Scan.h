// Plain value types every odometry core consumes: a 2D point cloud and one
// polar range scan as a sensor delivers it (no MRPT types).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "slamnav/common/Pose2.h"

namespace slamnav::odometry {

/// Points of one scan or map, in the frame the caller names (usually base or odom).
using Points2 = std::vector<Eigen::Vector2d>;

/// One planar range scan in the laser frame: beam i has range ranges_m[i] at
/// bearing angles_rad[i] (counter-clockwise, 0 = laser x axis). `valid` may be
/// empty (every beam valid) or hold one flag per beam.
struct PolarScan {
  std::vector<float> ranges_m;
  std::vector<double> angles_rad;
  std::vector<char> valid;
  common::Pose2 T_base_laser;  ///< laser pose on the robot
  double stamp_s = 0.0;
};

/// Evenly spaced bearings: `n` beams over `fov_rad`, centred on the laser x axis.
std::vector<double> evenBearings(std::size_t n, double fov_rad);

}  // namespace slamnav::odometry
