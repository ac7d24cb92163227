#include "slamnav/common/Pose2.h"

namespace slamnav::common {

double wrapAngle(double rad) {
  double a = std::remainder(rad, 2.0 * M_PI);
  if (a <= -M_PI) a += 2.0 * M_PI;
  return a;
}

Pose2 Pose2::operator*(const Pose2& b) const {
  const double c = std::cos(yaw), s = std::sin(yaw);
  return Pose2(x + c * b.x - s * b.y, y + s * b.x + c * b.y, yaw + b.yaw);
}

Eigen::Vector2d Pose2::operator*(const Eigen::Vector2d& p) const {
  return rotation() * p + translation();
}

Pose2 Pose2::inverse() const {
  const double c = std::cos(yaw), s = std::sin(yaw);
  return Pose2(-c * x - s * y, s * x - c * y, -yaw);
}

Eigen::Matrix2d Pose2::rotation() const {
  const double c = std::cos(yaw), s = std::sin(yaw);
  Eigen::Matrix2d R;
  R << c, -s, s, c;
  return R;
}

Eigen::Matrix3d Pose2::matrix() const {
  Eigen::Matrix3d T = Eigen::Matrix3d::Identity();
  T.topLeftCorner<2, 2>() = rotation();
  T(0, 2) = x;
  T(1, 2) = y;
  return T;
}

Pose2 interpolate(const Pose2& a, const Pose2& b, double s) {
  return Pose2(a.x + s * (b.x - a.x), a.y + s * (b.y - a.y), a.yaw + s * wrapAngle(b.yaw - a.yaw));
}

}  // namespace slamnav::common
