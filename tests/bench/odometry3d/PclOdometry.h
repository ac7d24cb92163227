// The PCL peer of the 3D benchmark: frame-to-frame odometry with PCL's NDT,
// ICP or GICP (pcl::NormalDistributionsTransform, IterativeClosestPoint,
// GeneralizedIterativeClosestPoint). Eigen-only interface: PCL stays in the .cpp.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <string>

namespace slamnav::bench {

class PclOdometry {
 public:
  /// method: ndt | icp | gicp; the parameters follow the seed (NDT resolution 1 m,
  /// ICP max correspondence 1 m, 30 iterations).
  explicit PclOdometry(const std::string& method);
  ~PclOdometry();
  /// A preprocessed sweep (base frame); returns T_odom_base. The first sweep is the origin.
  Eigen::Isometry3d update(const Eigen::Matrix3Xf& points);
  bool lastConverged() const { return last_converged_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  Eigen::Isometry3d T_odom_base_ = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d last_delta_ = Eigen::Isometry3d::Identity();
  bool last_converged_ = true;
};

}  // namespace slamnav::bench
