#include "slamnav/odometry3d/LocalMap3D.h"

namespace slamnav::odometry3d {

void LocalMap3D::update(const Cloud3& cloud_in_base, const Eigen::Isometry3d& T_odom_base) {
  const Eigen::Matrix3f R = T_odom_base.rotation().cast<float>();
  const Eigen::Vector3f t = T_odom_base.translation().cast<float>();
  map_.insert((R * cloud_in_base.xyz).colwise() + t);
  map_.removeFarFrom(T_odom_base.translation(), p_.radius_m);
  map_.shrinkTo(p_.max_points, T_odom_base.translation(), p_.thin_points_per_voxel);
}

}  // namespace slamnav::odometry3d
