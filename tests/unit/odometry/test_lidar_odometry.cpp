// Lidar odometry: synthetic sanity checks and the regression on the first 300
// scans of the ACES log against its ground truth.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "CarmenLog.h"
#include "SyntheticWorld.h"
#include "slamnav/odometry/LidarOdometry.h"
#include "slamnav/odometry/ScanPreprocessor.h"

using namespace slamnav;
using namespace slamnav::odometry;

TEST(LidarOdometry, TracksASyntheticPathWithoutWheelOdometry) {
  const test::World w = test::room();
  LidarOdometry odo(OdometryParams{}, MatcherParams{});
  common::Pose2 T_true(-2.0, -1.0, 0.3);
  const common::Pose2 T_world_odom = T_true;  // odom frame = first pose
  const common::Pose2 step(0.08, 0.0, 0.02);
  for (int i = 0; i < 60; ++i) {
    const OdometryResult r = odo.registerFrame(test::castScan(w, T_true, 360, 2 * M_PI), 0.1 * i);
    if (i > 0) {
      EXPECT_TRUE(r.registered) << i;
      EXPECT_EQ(r.prediction, PredictionSource::ConstantVelocity);
    }
    const common::Pose2 e = common::between(T_world_odom.inverse() * T_true, r.T_odom_base);
    EXPECT_LT(std::hypot(e.x, e.y), 5e-3) << i;
    EXPECT_LT(std::abs(e.yaw), 2e-3) << i;  // corner points pair point-to-point with the map's samples
    T_true = T_true * step;
  }
}

// Slow, well-predicted motion shrinks the pairing distance; then a fast turn
// with the wheel yaw 20 deg wrong puts the prior outside ICP's basin, and the
// correlative retry around the prior finds the right pose.
OdometryResult fastTurnAfterSlowMotion(const OdometryParams& params) {
  const test::World w = test::room();
  LidarOdometry odo(params, MatcherParams{});
  common::Pose2 T(0.0, 0.0, 0.0);
  const common::Pose2 step(0.1, 0.0, 0.0);
  for (int i = 0; i < 15; ++i, T = T * step)
    odo.registerFrame(test::castScan(w, T, 180, M_PI), 0.1 * i, i ? std::optional<common::Pose2>(step) : std::nullopt);
  const common::Pose2 turn(0.05, 0.0, 35 * M_PI / 180), wheel(0.05, 0.0, 15 * M_PI / 180);
  return odo.registerFrame(test::castScan(w, T * turn, 180, M_PI), 1.5, wheel);
}

TEST(LidarOdometry, RecoversFromABadPriorInAFastTurn) {
  const common::Pose2 truth = common::Pose2(1.5, 0, 0) * common::Pose2(0.05, 0.0, 35 * M_PI / 180);
  const OdometryResult r = fastTurnAfterSlowMotion(OdometryParams{});
  ASSERT_TRUE(r.registered) << toString(r.match.status);
  EXPECT_TRUE(r.recovered);
  EXPECT_LT(r.pairing_distance_m, 0.5);
  EXPECT_NEAR(r.T_odom_base.yaw, truth.yaw, 2e-3);
  EXPECT_NEAR(r.T_odom_base.x, truth.x, 0.01);
  EXPECT_NEAR(r.T_odom_base.y, truth.y, 0.01);
  // Without the retry the same frame is lost or wrong.
  OdometryParams no_retry;
  no_retry.recovery_overlap = 0;
  const OdometryResult p = fastTurnAfterSlowMotion(no_retry);
  EXPECT_TRUE(!p.registered || std::abs(p.T_odom_base.yaw - truth.yaw) > 0.01);
}

// In a corridor the scan says nothing about forward motion: the wheel prior
// must carry it, while the scans still fix the lateral offset and heading.
TEST(LidarOdometry, CorridorFallsBackToTheWheelPriorAlongIt) {
  const test::World w = test::corridor();
  LidarOdometry odo(OdometryParams{}, MatcherParams{});
  common::Pose2 T_true(0.0, 0.3, 0.0);
  const common::Pose2 step(0.2, 0.0, 0.0);
  const common::Pose2 wheel(0.21, 0.01, 0.002);  // 5 % long, drifting sideways and turning
  OdometryResult r;
  for (int i = 0; i < 40; ++i) {
    r = odo.registerFrame(test::castScan(w, T_true, 360, 2 * M_PI, 10.0), 0.1 * i,
                          i == 0 ? std::nullopt : std::optional<common::Pose2>(wheel));
    if (i > 0) {
      EXPECT_EQ(r.match.degenerate_dims, 1) << i;
    }
    T_true = T_true * step;
  }
  const common::Pose2 T_last_true = common::Pose2(0.0, 0.3, 0.0).inverse() * (T_true * step.inverse());
  EXPECT_NEAR(r.T_odom_base.x, 39 * 0.21, 0.05);  // forward: the wheel's (too long) estimate
  EXPECT_NEAR(r.T_odom_base.y, T_last_true.y, 0.01);  // lateral: the scans'
  EXPECT_NEAR(r.T_odom_base.yaw, 0.0, 2e-3);
}

// ACES (CARMEN, scans ~1 m / 10 deg apart, simulated noisy wheel odometry).
TEST(LidarOdometry, AcesFirst300ScansDriftFarBelowOdometry) {
  const std::string dir = std::string(SLAMNAV_SHARED_DATASETS) + "/carmen/";
  const auto scans = test::readFlaser(dir + "aces.log.gz", 300);
  const auto gt = test::readTum(dir + "aces.gt.tum");
  ASSERT_EQ(scans.size(), 300u);
  LidarOdometry odo(OdometryParams{}, MatcherParams{});
  const PreprocessParams pre;
  std::vector<common::Pose2> est, wheel, truth;
  int registered = 0;
  for (std::size_t i = 0; i < scans.size(); ++i) {
    std::optional<common::Pose2> inc;
    if (i > 0) inc = common::between(scans[i - 1].T_odom_base, scans[i].T_odom_base);
    const OdometryResult r = odo.registerFrame(preprocessScan(test::toPolar(scans[i]), pre), scans[i].stamp_s, inc);
    registered += r.registered;
    est.push_back(r.T_odom_base);
    wheel.push_back(scans[i].T_odom_base);
    const auto g = gt.find(scans[i].stamp_s);
    ASSERT_NE(g, gt.end()) << scans[i].stamp_s;
    truth.push_back(g->second);
  }
  const double ate_lidar = test::ateRmse(est, truth), ate_wheel = test::ateRmse(wheel, truth);
  const test::Rpe rpe_lidar = test::rpe(est, truth, 10), rpe_wheel = test::rpe(wheel, truth, 10);
  std::cout << "ACES 300 scans: lidar odometry ATE " << ate_lidar << " m, RPE(10) " << rpe_lidar.translation_m
            << " m " << rpe_lidar.rotation_rad * 180 / M_PI << " deg; wheel odometry ATE " << ate_wheel
            << " m, RPE(10) " << rpe_wheel.translation_m << " m " << rpe_wheel.rotation_rad * 180 / M_PI
            << " deg; registered " << registered << "\n";
  EXPECT_GE(registered, 290);
  // Odometry drifts without bound (no loop closure): 300 scans are 208 m of travel.
  EXPECT_LT(ate_lidar, 0.1 * ate_wheel);
  EXPECT_LT(ate_lidar, 1.0);
  EXPECT_LT(rpe_lidar.translation_m, 0.4 * rpe_wheel.translation_m);
  EXPECT_LT(rpe_lidar.rotation_rad, 0.25 * rpe_wheel.rotation_rad);
}
