// A 3D lidar sweep as plain Eigen/std types: points plus optional per-point
// time, ring and intensity. The producer documents the frame (sensor or base).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

namespace slamnav::odometry3d {

struct Cloud3 {
  Eigen::Matrix3Xf xyz;            ///< points, one per column
  std::vector<float> time_s;       ///< per-point time relative to `stamp_s` (empty: no per-point time)
  std::vector<std::uint8_t> ring;  ///< laser ring (empty: unknown)
  std::vector<float> intensity;    ///< empty: unknown
  double stamp_s = 0;              ///< sweep reference stamp (the time the pose refers to)

  std::size_t size() const { return static_cast<std::size_t>(xyz.cols()); }
  bool empty() const { return xyz.cols() == 0; }
  bool hasTime() const { return !time_s.empty(); }
  bool hasRing() const { return !ring.empty(); }
};

/// The points `indices` of `cloud` (with their attributes), in that order.
Cloud3 selectPoints(const Cloud3& cloud, const std::vector<int>& indices);

/// Every point moved by T (attributes and stamp kept).
Cloud3 transformCloud(const Cloud3& cloud, const Eigen::Isometry3d& T);

/// Concatenation (attributes kept only when both have them); stamp of `a`.
Cloud3 concatenate(const Cloud3& a, const Cloud3& b);

}  // namespace slamnav::odometry3d
