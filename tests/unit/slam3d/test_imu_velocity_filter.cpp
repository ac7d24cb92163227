// ImuVelocityFilter: along a direction the registration did not measure, the
// position and velocity follow the IMU's kinematics exactly (nothing pulls them
// to the registered position there); along a measured one, a wrong start
// velocity is corrected by the registered positions.
#include <gtest/gtest.h>

#include "slamnav/slam3d/ImuVelocityFilter.h"

using namespace slamnav;
using slam3d::ImuVelocityFilter;

namespace {
const Eigen::Vector3d kG(0, 0, -9.80665);
// Increments over dt of a body with identity orientation and constant acceleration a (world).
imu::PreintegratedImu increments(const Eigen::Vector3d& a, double dt) {
  imu::PreintegratedImu pre;
  pre.dt_s = dt;
  const Eigen::Vector3d f = a - kG;  // specific force
  pre.dv = f * dt;
  pre.dp = 0.5 * f * dt * dt;
  return pre;
}
}  // namespace

TEST(ImuVelocityFilter, FollowsTheImuAlongAnUnmeasuredAxis) {
  ImuVelocityFilter f;
  f.reset(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 0.05);
  const Eigen::Vector3d a(1.5, 0.0, 0.0);  // accelerating along x, the corridor's axis
  const double dt = 0.1;
  Eigen::Matrix3Xd along_x(3, 1);
  along_x << 1, 0, 0;
  Eigen::Vector3d p = Eigen::Vector3d::Zero(), v = Eigen::Vector3d::Zero();
  for (int k = 0; k < 50; ++k) {
    f.predict(Eigen::Matrix3d::Identity(), increments(a, dt), kG, 0.002);
    p += v * dt + 0.5 * a * dt * dt;
    v += a * dt;
    // The registration "kept" a stale x (as a stuck lidar pose would) and measured y, z right:
    // the stale x must not leak in.
    f.correct(Eigen::Vector3d(0.0, p.y(), p.z()), along_x);
  }
  EXPECT_NEAR(f.velocity().x(), v.x(), 1e-9);  // 7.5 m/s
  EXPECT_NEAR(f.position().x(), p.x(), 1e-9);  // 18.75 m
  EXPECT_NEAR(f.velocity().y(), 0.0, 1e-9);
  EXPECT_NEAR(f.velocity().z(), 0.0, 1e-9);
}

TEST(ImuVelocityFilter, MeasuredPositionsCorrectAWrongVelocity) {
  ImuVelocityFilter f;
  f.reset(Eigen::Vector3d::Zero(), Eigen::Vector3d(0.0, 0.5, 0.0), 0.5);  // 0.5 m/s wrong along y
  const double dt = 0.1;
  for (int k = 0; k < 30; ++k) {
    f.predict(Eigen::Matrix3d::Identity(), increments(Eigen::Vector3d::Zero(), dt), kG, 0.002);
    f.correct(Eigen::Vector3d::Zero(), Eigen::Matrix3Xd(3, 0));  // it stands, every axis measured
  }
  EXPECT_LT(f.velocity().norm(), 0.05);
  EXPECT_LT(f.position().norm(), 0.05);
}

TEST(ImuVelocityFilter, ACorrectionLeavesTheUnmeasuredDirectionAsPredicted) {
  ImuVelocityFilter f;
  f.reset(Eigen::Vector3d::Zero(), Eigen::Vector3d(2.0, 0.3, 0.0), 0.3);
  f.predict(Eigen::Matrix3d::Identity(), increments(Eigen::Vector3d::Zero(), 0.1), kG, 0.002);
  const Eigen::Vector3d axis = Eigen::Vector3d(1, 1, 0).normalized();  // an oblique degenerate axis
  const Eigen::Vector3d p0 = f.position(), v0 = f.velocity();
  Eigen::Matrix3Xd u(3, 1);
  u.col(0) = 3.0 * axis;  // any scale
  f.correct(p0 + Eigen::Vector3d(5.0, 5.0, 0.0) + Eigen::Vector3d(0, 0, 0.2), u);  // 7 m along the axis, 0.2 off it
  EXPECT_NEAR(axis.dot(f.position() - p0), 0.0, 1e-6);
  EXPECT_NEAR(axis.dot(f.velocity() - v0), 0.0, 1e-6);
  EXPECT_GT(f.position().z() - p0.z(), 0.05);  // the measured z moved it
}
