// The bounded local map of the 3D odometry: a Target3D in the odom frame that
// every registered sweep is added to, with the voxels farther than radius_m
// from the current pose dropped and a hard cap on the point count (memory
// stays flat over any run length). INI section [local_map3d].
#pragma once

#include <Eigen/Geometry>

#include "slamnav/odometry3d/Cloud3.h"
#include "slamnav/odometry3d/Target3D.h"

namespace slamnav::odometry3d {

struct LocalMap3DParams {
  Target3DParams target;      ///< voxel, points per voxel, normals, NDT cells
  double radius_m = 100.0;    ///< voxels farther from the pose are dropped (>= the sweep's max range)
  std::size_t max_points = 300000;  ///< hard cap: the farthest voxels go first
  /// Under the cap, the farthest voxels are first thinned to this many points (their Gaussian and
  /// plane stay, so far walls keep constraining x / y / yaw) before any voxel is dropped; 0 = drop only.
  int thin_points_per_voxel = 0;

  template <class V>
  void visit(V& v) {
    target.visit(v);
    v.field("radius_m", radius_m, "local map radius around the pose", config::positive());
    v.field("max_points", max_points, "hard cap on the local map's points", config::atLeast(100));
    v.field("thin_points_per_voxel", thin_points_per_voxel,
            "over the cap: thin the farthest voxels to this many points before dropping any (0 = drop only)",
            config::between(0, 10000));
  }
  void validate() const {
    target.validate();
    if (thin_points_per_voxel > target.max_points_per_voxel)
      throw config::InvalidParam("thin_points_per_voxel", "must be <= max_points_per_voxel");
  }
};

class LocalMap3D {
 public:
  explicit LocalMap3D(const LocalMap3DParams& p) : p_(p), map_(p.target) {}
  /// cloud in the base frame, added at T_odom_base; then the map is cropped around it.
  void update(const Cloud3& cloud_in_base, const Eigen::Isometry3d& T_odom_base);
  const Target3D& target() const { return map_; }
  std::size_t size() const { return map_.size(); }
  bool empty() const { return map_.empty(); }

 private:
  LocalMap3DParams p_;
  Target3D map_;
};

}  // namespace slamnav::odometry3d
