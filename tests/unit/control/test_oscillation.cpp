#include <gtest/gtest.h>

#include "slamnav/control/OscillationDetector.h"

using namespace slamnav;
using namespace slamnav::control;
using common::Pose2;

TEST(Oscillation, AlternatingTurnsInPlaceRaiseTheFlag) {
  OscillationDetector d;  // 3 flips within 4 s
  const Pose2 here(1, 1, 0);
  EXPECT_FALSE(d.update(0.0, {0.0, 0.5}, here));
  EXPECT_FALSE(d.update(0.5, {0.0, -0.5}, here));
  EXPECT_FALSE(d.update(1.0, {0.0, 0.5}, here));
  EXPECT_TRUE(d.update(1.5, {0.0, -0.5}, here));
}

TEST(Oscillation, SteadyTurningAndSlowFlipsDoNot) {
  OscillationDetector d;
  for (int k = 0; k < 50; ++k) EXPECT_FALSE(d.update(0.1 * k, {0.3, 0.4}, Pose2(0.03 * k, 0, 0)));
  OscillationDetector slow;
  for (int k = 0; k < 10; ++k) EXPECT_FALSE(slow.update(3.0 * k, {0.0, k % 2 ? 0.5 : -0.5}, Pose2()));
  OscillationDetector tiny;  // below min_w the sign does not count
  for (int k = 0; k < 20; ++k) EXPECT_FALSE(tiny.update(0.1 * k, {0.2, k % 2 ? 0.01 : -0.01}, Pose2()));
}

TEST(Oscillation, HysteresisHoldsUntilTheRobotMoves) {
  OscillationDetector d;
  Pose2 here(1, 1, 0);
  for (int k = 0; k < 4; ++k) d.update(0.5 * k, {0.0, k % 2 ? -0.5 : 0.5}, here);
  ASSERT_TRUE(d.oscillating());
  // Commands calm down, flips leave the window: still flagged while in place.
  for (int k = 0; k < 100; ++k) EXPECT_TRUE(d.update(2.0 + 0.1 * k, {0.0, 0.0}, here));
  // Wiggling back and forth by 60 deg does not clear it (net rotation 0).
  EXPECT_TRUE(d.update(20.0, {0, 0}, Pose2(1, 1, 1.0)));
  EXPECT_TRUE(d.update(20.1, {0, 0}, Pose2(1, 1, 0.0)));
  EXPECT_TRUE(d.update(20.2, {0.2, 0}, Pose2(1.2, 1, 0)));
  EXPECT_FALSE(d.update(20.3, {0.2, 0}, Pose2(1.31, 1, 0)));  // 0.31 m travelled
}

#include "slamnav/control/ProgressChecker.h"

TEST(ProgressChecker, StuckAfterTheAllowanceUnlessTheRobotMoves) {
  ProgressChecker pc;  // 0.5 m within 10 s
  EXPECT_TRUE(pc.update(Pose2(0, 0, 0), 0.0));
  EXPECT_TRUE(pc.update(Pose2(0.3, 0, 0), 9.0));
  EXPECT_FALSE(pc.update(Pose2(0.4, 0, 0), 10.5));
  EXPECT_TRUE(pc.update(Pose2(0.6, 0, 0), 11.0));  // moved 0.6 m from the baseline: progress, new baseline
  EXPECT_TRUE(pc.update(Pose2(0.6, 0, 3.0), 20.0));
  EXPECT_FALSE(pc.update(Pose2(0.6, 0, 0), 21.5));  // turning in place is no progress
  pc.reset();
  EXPECT_TRUE(pc.update(Pose2(0.6, 0, 0), 22.0));
}
