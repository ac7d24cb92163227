// ClockGuard: backward and forward clock jumps on a device, rebase and keep.
#include <gtest/gtest.h>

#include "slamnav/live/ClockGuard.h"

using namespace slamnav::live;

namespace {
ClockGuardParams params(ClockJumpPolicy p, double scale = 1.0) {
  ClockGuardParams c;
  c.policy = p;
  c.time_scale = scale;
  return c;
}
}  // namespace

TEST(ClockGuard, SteadyClockIsLeftAlone) {
  ClockGuard g(params(ClockJumpPolicy::Rebase));
  for (int i = 0; i < 100; ++i) {
    const double t = 1000 + 0.1 * i;
    const auto v = g.check(t, 5 + 0.1 * i + 0.003 * (i % 3));  // host jitter
    EXPECT_FALSE(v.jump);
    EXPECT_DOUBLE_EQ(v.stamp_s, t);
  }
  EXPECT_EQ(g.jumps(), 0);
}

TEST(ClockGuard, BackwardJumpIsRebasedOntoHostTime) {
  ClockGuard g(params(ClockJumpPolicy::Rebase));
  for (int i = 0; i < 10; ++i) g.check(1000 + 0.1 * i, 0.1 * i);
  // The device clock goes back 30 s between samples 9 and 10.
  const auto v = g.check(1000 + 1.0 - 30, 1.0);
  EXPECT_TRUE(v.jump);
  EXPECT_NEAR(v.jump_s, -30, 1e-9);
  EXPECT_NEAR(v.stamp_s, 1000 + 1.0, 1e-9);  // continues from 1000.9 + 0.1 s of host time
  const auto w = g.check(1000 + 1.1 - 30, 1.1);
  EXPECT_FALSE(w.jump);
  EXPECT_NEAR(w.stamp_s, 1001.1, 1e-9);
  EXPECT_EQ(g.jumps(), 1);
}

TEST(ClockGuard, KeepCountsTheJumpOnceAndPassesStamps) {
  ClockGuard g(params(ClockJumpPolicy::Keep));
  for (int i = 0; i < 10; ++i) g.check(1000 + 0.1 * i, 0.1 * i);
  EXPECT_TRUE(g.check(970.0, 1.0).jump);
  const auto w = g.check(970.1, 1.1);
  EXPECT_FALSE(w.jump);
  EXPECT_DOUBLE_EQ(w.stamp_s, 970.1);
  EXPECT_EQ(g.jumps(), 1);
}

TEST(ClockGuard, ForwardLeapBeyondHostTimeIsAJump) {
  ClockGuard g(params(ClockJumpPolicy::Rebase));
  g.check(100.0, 0.0);
  g.check(100.1, 0.1);
  const auto v = g.check(100.2 + 3600, 0.2);  // an hour ahead after 0.1 s
  EXPECT_TRUE(v.jump);
  EXPECT_NEAR(v.stamp_s, 100.2, 1e-9);
  // A long pause of the device with host time passing is not a jump.
  EXPECT_FALSE(g.check(100.2 + 3600 + 20, 20.2).jump);
}

TEST(ClockGuard, WithoutTimeScaleOnlyBackwardJumpsCount) {
  ClockGuard g(params(ClockJumpPolicy::Rebase, 0.0));  // replay as fast as possible
  for (int i = 0; i < 10; ++i) g.check(1000 + 0.1 * i, 1e-4 * i);
  EXPECT_FALSE(g.check(1000 + 50, 0.002).jump);  // a gap in the log, host time irrelevant
  const auto v = g.check(1000, 0.003);
  EXPECT_TRUE(v.jump);
  EXPECT_NEAR(v.stamp_s, 1050 + 0.1, 1e-6);  // last + typical period
}
