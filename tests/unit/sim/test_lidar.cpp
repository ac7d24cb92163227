#include <gtest/gtest.h>

#include <mrpt/obs/CObservation2DRangeScan.h>

#include "TestWorlds.h"
#include "slamnav/sim/Lidar.h"

using namespace slamnav;
using namespace slamnav::sim;

namespace {
LidarParams quietLidar() {
  LidarParams p;
  p.fov_deg = 180;
  p.beams = 181;  // 1 degree apart, beam 90 looks straight ahead
  p.range_noise_std_m = 0;
  p.max_range_m = 10;
  return p;
}
}  // namespace

TEST(Lidar, SeesAWallAtTheRightRange) {
  const WorldMap world = test::boxWorld(10, 0.05, 6.0, 0, 7.0, 10);  // wall face at x = 6
  Lidar lidar(quietLidar());
  const auto scan = lidar.scan(world, {2.0, 5.0, 0}, {}, 0);
  ASSERT_EQ(scan->getScanSize(), 181u);
  ASSERT_TRUE(scan->getScanRangeValidity(90));
  EXPECT_NEAR(scan->getScanRange(90), 4.0, 0.06);
  // 45 degrees to the left the same wall is sqrt(2) times further.
  ASSERT_TRUE(scan->getScanRangeValidity(135));
  EXPECT_NEAR(scan->getScanRange(135), 4.0 * std::sqrt(2.0), 0.1);
}

TEST(Lidar, AMovingObstacleAppearsInTheScan) {
  const WorldMap world = test::boxWorld(10, 0.05, 9.0, 0, 10, 10);
  Lidar lidar(quietLidar());
  const common::Pose2 T_world_base(1.0, 5.0, 0);
  const auto without = lidar.scan(world, T_world_base, {}, 0);
  const auto with = lidar.scan(world, T_world_base, {Shape2::circle({4.0, 5.0}, 0.5)}, 0);
  EXPECT_NEAR(without->getScanRange(90), 8.0, 0.06);
  EXPECT_NEAR(with->getScanRange(90), 2.5, 1e-4);
  EXPECT_NEAR(with->getScanRange(10), without->getScanRange(10), 1e-6);  // far to the side: unchanged
}

TEST(Lidar, RangeNoiseHasTheConfiguredSpread) {
  const WorldMap world = test::boxWorld(10, 0.05, 6.0, 0, 7.0, 10);
  LidarParams p = quietLidar();
  p.range_noise_std_m = 0.05;
  Lidar lidar(p);
  double sum = 0, sum2 = 0;
  const int n = 200;
  for (int i = 0; i < n; ++i) {
    const double r = lidar.scan(world, {2.0, 5.0, 0}, {Shape2::circle({4.0, 5.0}, 0.5)}, 0)->getScanRange(90);
    sum += r;
    sum2 += r * r;
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 1.5, 0.02);
  EXPECT_NEAR(sd, 0.05, 0.015);
}
