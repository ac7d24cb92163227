// Ground segmentation for a vehicle lidar (LeGO-LOAM's idea, without the range
// image): cells of a polar grid around the base keep their lowest points, a plane
// is fitted to the candidates near the expected ground height by RANSAC-free
// iterative least squares, and points within a band of it are ground.
#pragma once

#include <vector>

#include "slamnav/odometry3d/Cloud3.h"

namespace slamnav::odometry3d {

struct GroundParams {
  double sensor_height_m = 1.8;     ///< expected ground at z = -sensor_height_m in the cloud frame (0: base frame on the ground)
  double seed_band_m = 0.4;         ///< initial candidates: |z - expected| below this
  double distance_m = 0.15;         ///< ground: within this of the fitted plane
  double max_slope_deg = 15.0;      ///< the fitted plane may tilt this much; else no ground found
  int iterations = 3;               ///< refits with the points within distance_m
};

struct GroundSplit {
  std::vector<int> ground;      ///< indices into the cloud
  std::vector<int> non_ground;
  Eigen::Vector4d plane = Eigen::Vector4d(0, 0, 1, 0);  ///< n.x + d = 0, n up
  bool found = false;           ///< false: no plausible plane, every point is non-ground
};

GroundSplit segmentGround(const Cloud3& cloud, const GroundParams& p);

}  // namespace slamnav::odometry3d
