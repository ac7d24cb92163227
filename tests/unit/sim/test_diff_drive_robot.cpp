#include <gtest/gtest.h>

#include <cmath>

#include "slamnav/sim/DiffDriveRobot.h"

using namespace slamnav;
using sim::DiffDriveRobot;

namespace {
sim::OdometryNoiseParams noNoise() {
  sim::OdometryNoiseParams n;
  n.xy_std_per_m = n.yaw_std_deg_per_m = n.yaw_std_per_rad = n.yaw_bias_per_rad = 0;
  return n;
}
sim::DiffDriveLimits fastLimits() {
  sim::DiffDriveLimits l;
  l.max_acc_mps2 = l.max_acc_degps2 = 1e6;  // instant velocity changes
  return l;
}
}  // namespace

TEST(DiffDriveRobot, StraightLineFollowsCommandedSpeed) {
  DiffDriveRobot r(fastLimits(), noNoise(), {1, 2, M_PI / 2});
  r.command(0.5, 0);
  for (int i = 0; i < 40; ++i) r.step(0.05);
  EXPECT_NEAR(r.T_world_base().x, 1.0, 1e-9);
  EXPECT_NEAR(r.T_world_base().y, 3.0, 1e-9);
  EXPECT_NEAR(r.distanceTravelled(), 1.0, 1e-9);
}

TEST(DiffDriveRobot, ConstantTwistDrawsACircleOfRadiusVOverW) {
  DiffDriveRobot r(fastLimits(), noNoise(), {0, 0, 0});
  r.command(0.5, 0.5);  // radius 1 m, centre (0, 1)
  const double period = 2 * M_PI / 0.5;
  const int n = 400;
  for (int i = 0; i < n / 2; ++i) r.step(period / n);
  EXPECT_NEAR(r.T_world_base().x, 0.0, 1e-9);  // half a turn: opposite side
  EXPECT_NEAR(r.T_world_base().y, 2.0, 1e-9);
  for (int i = 0; i < n / 2; ++i) r.step(period / n);
  EXPECT_NEAR(r.T_world_base().x, 0.0, 1e-9);
  EXPECT_NEAR(r.T_world_base().y, 0.0, 1e-9);
}

TEST(DiffDriveRobot, AccelerationAndSpeedLimitsHold) {
  sim::DiffDriveLimits l;
  l.max_v_mps = 1.0;
  l.max_acc_mps2 = 0.5;
  DiffDriveRobot r(l, noNoise(), {});
  r.command(5.0, 0);
  r.step(1.0);
  EXPECT_NEAR(r.v(), 0.5, 1e-12);  // accel-limited
  for (int i = 0; i < 5; ++i) r.step(1.0);
  EXPECT_NEAR(r.v(), 1.0, 1e-12);  // speed-limited
  r.command(0, 100);
  r.step(0.01);
  EXPECT_LE(std::abs(r.w()), l.max_acc_degps2 * M_PI / 180 * 0.01 + 1e-12);
}

TEST(DiffDriveRobot, OdometryDriftsWithNoiseButGroundTruthDoesNot) {
  sim::OdometryNoiseParams n;
  n.xy_std_per_m = 0.05;
  n.yaw_bias_per_rad = 0.05;
  DiffDriveRobot noisy(fastLimits(), n, {}), clean(fastLimits(), noNoise(), {});
  for (auto* r : {&noisy, &clean}) {
    r->command(0.5, 0.3);
    for (int i = 0; i < 200; ++i) r->step(0.05);
  }
  EXPECT_NEAR(noisy.T_world_base().x, clean.T_world_base().x, 1e-12);
  EXPECT_NEAR(clean.T_odom_base().x, clean.T_world_base().x, 1e-9);
  const double drift = (noisy.T_odom_base().translation() - noisy.T_world_base().translation()).norm();
  EXPECT_GT(drift, 0.01);
  EXPECT_LT(drift, 1.5);
}
