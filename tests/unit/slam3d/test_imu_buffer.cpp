// The IMU buffer's time-alignment policy (seed 000 §2.1): bad stamps dropped,
// gaps split coverage, and what it integrates matches the true motion.
#include <gtest/gtest.h>

#include <cmath>

#include "slamnav/imu/So3.h"
#include "slamnav/slam3d/ImuBuffer.h"

using namespace slamnav;
using namespace slamnav::slam3d;

namespace {
imu::ImuSample sample(double t, const Eigen::Vector3d& w = Eigen::Vector3d(0, 0, 0.5),
                      const Eigen::Vector3d& a = Eigen::Vector3d(0, 0, 9.80665)) {
  imu::ImuSample s;
  s.stamp_s = t;
  s.gyro_radps = w;
  s.accel_mps2 = a;
  return s;
}
}  // namespace

TEST(ImuBuffer, DropsNonIncreasingAndNonFiniteSamples) {
  ImuBuffer b(0.05, 0.05);
  EXPECT_FALSE(b.add(sample(1.0)));
  EXPECT_FALSE(b.add(sample(1.005)));
  const auto dup = b.add(sample(1.005));
  ASSERT_TRUE(dup);
  EXPECT_NE(dup->find("not after"), std::string::npos);
  EXPECT_TRUE(b.add(sample(1.001)));  // back in time
  EXPECT_TRUE(b.add(sample(1.01, Eigen::Vector3d(NAN, 0, 0))));
  EXPECT_EQ(b.stats().accepted, 2u);
  EXPECT_EQ(b.stats().dropped_non_increasing, 2u);
  EXPECT_EQ(b.stats().dropped_non_finite, 1u);
}

TEST(ImuBuffer, GapSplitsCoverage) {
  ImuBuffer b(0.05, 0.05);
  for (int i = 0; i <= 200; ++i) b.add(sample(i * 0.005));  // 0 .. 1 s at 200 Hz
  const auto gap = b.add(sample(1.5));                      // 0.5 s without data
  ASSERT_TRUE(gap);
  EXPECT_NE(gap->find("gap"), std::string::npos);
  for (int i = 1; i <= 100; ++i) b.add(sample(1.5 + i * 0.005));
  EXPECT_TRUE(b.covers(0.2, 0.9));
  EXPECT_TRUE(b.covers(1.6, 1.9));
  EXPECT_FALSE(b.covers(0.9, 1.6));  // spans the gap: no IMU prediction, no IMU factor
  EXPECT_FALSE(b.covers(1.9, 2.5));  // beyond the last sample
  EXPECT_EQ(b.stats().gaps, 1u);
  EXPECT_NEAR(b.stats().largest_gap_s, 0.5, 1e-9);
}

TEST(ImuBuffer, RotationsMatchConstantRate) {
  ImuBuffer b(0.05, 0.05);
  const Eigen::Vector3d w(0.1, -0.2, 0.5), bias(0.01, 0.0, -0.02);
  for (int i = 0; i <= 400; ++i) b.add(sample(i * 0.005, w + bias));
  const auto R = b.rotationsAt(1.0, {0.9, 1.0, 1.5}, bias);
  EXPECT_LT((R[0] - imu::expSO3(-0.1 * w)).norm(), 1e-9);
  EXPECT_LT((R[1] - Eigen::Matrix3d::Identity()).norm(), 1e-12);
  EXPECT_LT((R[2] - imu::expSO3(0.5 * w)).norm(), 1e-9);
}

TEST(ImuBuffer, PreintegrationMatchesTrueMotion) {
  // Body turning at 0.3 rad/s about z while accelerating at 1 m/s^2 along its own x:
  // integrate the true state finely, compare with predict() from the preintegration.
  ImuBuffer b(0.05, 0.05);
  const double wz = 0.3, ax = 1.0, g = 9.80665;
  for (int i = 0; i <= 400; ++i) b.add(sample(i * 0.005, Eigen::Vector3d(0, 0, wz), Eigen::Vector3d(ax, 0, g)));
  const imu::PreintegratedImu pre = b.preintegrate(0.25, 1.75, imu::ImuNoiseParams{}, imu::ImuBias{});
  EXPECT_NEAR(pre.dt_s, 1.5, 1e-9);
  imu::NavState s0;
  s0.R_w_b = imu::expSO3(Eigen::Vector3d(0, 0, wz * 0.25));
  const imu::NavState s1 = imu::predict(s0, pre, g);
  // Ground truth by fine Euler integration in the world frame.
  Eigen::Vector3d p = Eigen::Vector3d::Zero(), v = Eigen::Vector3d::Zero();
  const int steps = 150000;
  const double dt = 1.5 / steps;
  for (int i = 0; i < steps; ++i) {
    const double yaw = wz * (0.25 + (i + 0.5) * dt);
    const Eigen::Vector3d a_w(ax * std::cos(yaw), ax * std::sin(yaw), 0.0);
    p += v * dt + 0.5 * a_w * dt * dt;
    v += a_w * dt;
  }
  EXPECT_LT((s1.p_w_b - p).norm(), 2e-3);
  EXPECT_LT((s1.v_w_b - v).norm(), 2e-3);
  EXPECT_LT((s1.R_w_b - imu::expSO3(Eigen::Vector3d(0, 0, wz * 1.75))).norm(), 1e-9);
  EXPECT_GT(pre.covariance.trace(), 0.0);
}
