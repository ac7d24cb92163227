#include <gtest/gtest.h>

#include <cmath>

#include "slamnav/control/GoalChecker.h"
#include "slamnav/control/RotateInPlace.h"

using namespace slamnav;
using namespace slamnav::control;
using common::Pose2;

TEST(GoalChecker, LatchesPositionThenRotatesThenReaches) {
  GoalChecker gc;  // 0.25 m, 10 deg, unlatch margin 0.15 m
  const Pose2 goal(5, 5, M_PI / 2);
  EXPECT_EQ(gc.update(Pose2(4.5, 5, 0), goal), GoalState::Approaching);
  EXPECT_EQ(gc.update(Pose2(4.8, 5, 0), goal), GoalState::RotatingToGoalYaw);
  // Drifting to 0.35 m while turning keeps the latch (0.25 + 0.15 = 0.40 m)...
  EXPECT_EQ(gc.update(Pose2(4.65, 5, 0.5), goal), GoalState::RotatingToGoalYaw);
  EXPECT_EQ(gc.update(Pose2(4.65, 5, M_PI / 2 - 0.1), goal), GoalState::Reached);
  // ...beyond it the latch releases.
  EXPECT_EQ(gc.update(Pose2(4.55, 5, M_PI / 2), goal), GoalState::Approaching);
  EXPECT_EQ(gc.update(Pose2(4.7, 5, M_PI / 2), goal), GoalState::Approaching);  // 0.30 m: not yet re-latched
  gc.reset();
  EXPECT_EQ(gc.update(Pose2(5, 5, -M_PI / 2), goal), GoalState::RotatingToGoalYaw);
}

TEST(GoalChecker, YawErrorWrapsTheShortWay) {
  EXPECT_NEAR(GoalChecker::yawError(Pose2(0, 0, 3.0), Pose2(0, 0, -3.0)), 2 * M_PI - 6.0, 1e-12);
}

TEST(RotateInPlace, TurnsTheShortWayAndStopsOnTheHeading) {
  RotateParams p;  // 1 rad/s, 2 rad/s^2, period 0.1 s
  EXPECT_GT(rotateTowards(1.0, {}, p).w_radps, 0.0);
  EXPECT_LT(rotateTowards(-1.0, {}, p).w_radps, 0.0);
  EXPECT_NEAR(rotateTowards(1.0, {}, p).w_radps, 0.2, 1e-12);  // acceleration-limited
  EXPECT_EQ(rotateTowards(1.0, {}, p).v_mps, 0.0);
  EXPECT_NEAR(rotateTowards(1.0, {0.3, 0.0}, p).v_mps, 0.22, 1e-12);  // brakes, does not stop dead
  // Simulated: reaches a 90 deg turn without overshooting more than the tolerance.
  double yaw = 0, w = 0, max_yaw = 0;
  for (int k = 0; k < 100; ++k) {
    w = rotateTowards(M_PI / 2 - yaw, {0.0, w}, p).w_radps;
    yaw += w * p.period_s;
    max_yaw = std::max(max_yaw, yaw);
  }
  EXPECT_NEAR(yaw, M_PI / 2, 0.02);
  EXPECT_LT(max_yaw, M_PI / 2 + 0.05);
}
