// Planar rigid transform T_a_b = (x, y, yaw): the pose of frame b in frame a.
// Composition follows the usual convention T_a_c = T_a_b * T_b_c.
#pragma once

#include <Eigen/Core>
#include <cmath>

namespace slamnav::common {

/// Wrap an angle to (-pi, pi].
double wrapAngle(double rad);

struct Pose2 {
  double x = 0, y = 0, yaw = 0;

  Pose2() = default;
  Pose2(double x_, double y_, double yaw_) : x(x_), y(y_), yaw(wrapAngle(yaw_)) {}

  Pose2 operator*(const Pose2& b) const;
  Eigen::Vector2d operator*(const Eigen::Vector2d& p) const;
  Pose2 inverse() const;
  Eigen::Vector2d translation() const { return {x, y}; }
  Eigen::Matrix2d rotation() const;
  Eigen::Matrix3d matrix() const;  ///< 3x3 homogeneous
};

/// T_a_b.inverse() * T_a_c = T_b_c: the increment from a to b expressed in a.
inline Pose2 between(const Pose2& T_w_a, const Pose2& T_w_b) { return T_w_a.inverse() * T_w_b; }

/// Interpolate on SE(2) (translation linear, yaw along the shortest arc), s in [0,1].
Pose2 interpolate(const Pose2& a, const Pose2& b, double s);

}  // namespace slamnav::common
