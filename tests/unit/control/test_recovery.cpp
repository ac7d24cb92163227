#include <gtest/gtest.h>

#include "Scene.h"
#include "slamnav/control/BackUpRecovery.h"
#include "slamnav/control/RotateRecovery.h"

using namespace slamnav;
using namespace slamnav::control;
using common::Pose2;

namespace {
const std::vector<Eigen::Vector2d> kNoScan;

template <class R>
RecoveryStatus runToEnd(R& rec, Pose2& T, const planning::Costmap& cm, const planning::Footprint& fp,
                        const std::vector<Eigen::Vector2d>& scan = kNoScan, double dt = 0.1) {
  Velocity2 v;
  rec.start(T, 0.0);
  for (int k = 1; k < 1000; ++k) {
    const CollisionChecker checker(cm, fp, T, scan, 0.05);
    const RecoveryStep s = rec.step(T, v, k * dt, checker);
    if (s.status != RecoveryStatus::Running) return s.status;
    v = s.cmd;
    T = scene::drive(T, v, dt);
  }
  return RecoveryStatus::Running;
}
}  // namespace

TEST(RotateRecovery, TurnsTheRequestedAngle) {
  const planning::Costmap cm = scene::costmapOf(scene::boxes(6, 6, {}), 0.25);
  const planning::Footprint fp = planning::Footprint::circle(0.25);
  for (double angle : {90.0, -180.0, 360.0}) {
    RotateRecoveryParams p;
    p.angle_deg = angle;
    RotateRecovery rec(p);
    Pose2 T(3, 3, 0.5);
    EXPECT_EQ(runToEnd(rec, T, cm, fp), RecoveryStatus::Succeeded) << angle;
    EXPECT_NEAR(common::wrapAngle(T.yaw - 0.5 - angle * M_PI / 180), 0.0, 3.0 * M_PI / 180) << angle;
    EXPECT_NEAR(T.x, 3.0, 1e-9);
  }
}

TEST(RotateRecovery, TimesOut) {
  const planning::Costmap cm = scene::costmapOf(scene::boxes(6, 6, {}), 0.25);
  RotateRecoveryParams p;
  p.angle_deg = 360;
  p.time_limit_s = 1.0;
  RotateRecovery rec(p);
  Pose2 T(3, 3, 0);
  EXPECT_EQ(runToEnd(rec, T, cm, planning::Footprint::circle(0.25)), RecoveryStatus::TimedOut);
}

TEST(RotateRecovery, LongFootprintNextToAWallIsBlocked) {
  // 1.0 x 0.4 m robot parallel to a wall 0.3 m from its centre line: spinning would hit it.
  const planning::Costmap cm = scene::costmapOf(scene::boxes(6, 6, {{0, 3.3, 6, 3.5}}), 0.2);
  const planning::Footprint fp = planning::Footprint::polygon({{0.5, 0.2}, {-0.5, 0.2}, {-0.5, -0.2}, {0.5, -0.2}});
  RotateRecovery rec;
  Pose2 T(3, 3.0, 0);
  EXPECT_EQ(runToEnd(rec, T, cm, fp), RecoveryStatus::Blocked);
  EXPECT_LT(std::abs(T.yaw), 0.6);  // stopped before contact
}

TEST(BackUpRecovery, ReversesTheDistanceInFreeSpace) {
  const planning::Costmap cm = scene::costmapOf(scene::boxes(6, 6, {}), 0.25);
  BackUpRecovery rec;
  Pose2 T(3, 3, 0);
  EXPECT_EQ(runToEnd(rec, T, cm, planning::Footprint::circle(0.25)), RecoveryStatus::Succeeded);
  EXPECT_NEAR(T.x, 3.0 - 0.3, 0.02);
}

TEST(BackUpRecovery, RefusesToReverseIntoAnObstacleSeenOnlyByTheScan) {
  const planning::Costmap cm = scene::costmapOf(scene::boxes(6, 6, {}), 0.25);
  BackUpRecovery rec;
  Pose2 T(3, 3, 0);
  EXPECT_EQ(runToEnd(rec, T, cm, planning::Footprint::circle(0.25), {{-0.38, 0.0}}), RecoveryStatus::Blocked);
  EXPECT_NEAR(T.x, 3.0, 1e-9);
}
