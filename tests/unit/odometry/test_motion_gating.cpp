// Motion gating ([odometry] gate_*) and the prior check ([odometry]
// prior_check_deg) of LidarOdometry on synthetic scans of a room.
#include <gtest/gtest.h>

#include <cmath>

#include "SyntheticWorld.h"
#include "slamnav/odometry/LidarOdometry.h"

using namespace slamnav;
using namespace slamnav::odometry;

namespace {
OdometryParams gated() {
  OdometryParams p;
  p.gate_distance_m = 0.02;
  p.gate_angle_deg = 1.0;
  p.gate_max_interval_s = 1.0;
  return p;
}
}  // namespace

TEST(OdometryGating, StandingScansAreNotMatchedMovingOnesAre) {
  const test::World w = test::room();
  LidarOdometry odo(gated(), MatcherParams{});
  const common::Pose2 zero, step(0.1, 0.0, 0.0);
  common::Pose2 T;
  // Move, stand for 5 scans (0.1 s apart), move again.
  std::vector<OdometryResult> r;
  for (int i = 0; i < 14; ++i) {
    const bool standing = i >= 4 && i < 9;
    const common::Pose2 inc = i == 0 ? zero : (standing ? zero : step);
    T = T * inc;
    const auto wheel = i == 0 ? std::nullopt : std::optional<common::Pose2>(inc);
    const auto g = odo.gate(0.1 * i, wheel);
    r.push_back(odo.registerFrame(test::castScan(w, T, 360, 2 * M_PI), 0.1 * i, wheel));
    EXPECT_EQ(g != LidarOdometry::Gate::Register, r.back().gated) << i;  // gate() predicts registerFrame
  }
  // Scan 4 is the first zero increment: the one before it moved, so it is matched.
  EXPECT_FALSE(r[4].gated);
  for (int i = 5; i < 9; ++i) {
    EXPECT_TRUE(r[i].gated) << i;
    EXPECT_TRUE(r[i].standing) << i;
    EXPECT_FALSE(r[i].registered) << i;
    EXPECT_FALSE(r[i].map_updated) << i;
    // The pose is the wheel's: the registered scan 4's pose.
    const common::Pose2 d = common::between(r[4].T_odom_base, r[i].T_odom_base);
    EXPECT_LT(std::hypot(d.x, d.y), 1e-12) << i;
  }
  for (int i = 9; i < 14; ++i) EXPECT_TRUE(r[i].registered && !r[i].gated) << i;
  // Tracking continued through the stop.
  const common::Pose2 e = common::between(T, r.back().T_odom_base);
  EXPECT_LT(std::hypot(e.x, e.y), 5e-3);
}

TEST(OdometryGating, RegistersAgainAfterTheMaxIntervalAndCreepingBeyondTheGate) {
  const test::World w = test::room();
  LidarOdometry odo(gated(), MatcherParams{});
  const common::Pose2 zero, creep(0.008, 0.0, 0.0);
  odo.registerFrame(test::castScan(w, {}, 360, 2 * M_PI), 0.0);
  odo.registerFrame(test::castScan(w, {}, 360, 2 * M_PI), 0.1, zero);
  // Standing for 1.5 s at 10 Hz: one scan per gate_max_interval_s is matched.
  int registered = 0;
  for (int i = 2; i <= 16; ++i) registered += odo.registerFrame(test::castScan(w, {}, 360, 2 * M_PI), 0.1 * i, zero).registered;
  EXPECT_EQ(registered, 1);
  // Creeping 8 mm per scan: gated (not standing) until 2 cm have accumulated.
  common::Pose2 T;
  std::vector<OdometryResult> r;
  for (int i = 17; i < 23; ++i) {
    T = T * creep;
    r.push_back(odo.registerFrame(test::castScan(w, T, 360, 2 * M_PI), 0.1 * i, creep));
  }
  int gated_moving = 0, matched = 0;
  for (const auto& x : r) gated_moving += x.gated && !x.standing, matched += x.registered;
  EXPECT_GE(gated_moving, 3);
  EXPECT_GE(matched, 2);
}

TEST(OdometryGating, NothingIsGatedWithoutWheelIncrementsOrWithTheGateOff) {
  const test::World w = test::room();
  LidarOdometry no_wheel(gated(), MatcherParams{});
  LidarOdometry off(OdometryParams{}, MatcherParams{});
  for (int i = 0; i < 6; ++i) {
    const Points2 scan = test::castScan(w, {}, 360, 2 * M_PI);
    EXPECT_FALSE(no_wheel.registerFrame(scan, 0.1 * i).gated) << i;
    EXPECT_FALSE(off.registerFrame(scan, 0.1 * i, i ? std::optional<common::Pose2>(common::Pose2()) : std::nullopt).gated)
        << i;
  }
}

// A fast turn (10 cm and 25 deg per scan) whose wheel increment misses most of
// the rotation (an odometry update that repeats the last pose): the pairing
// distance has shrunk on the well-predicted scans before, the wheel prior is 24
// deg off and fails; the constant-velocity prior of the turn so far is right,
// and the prior check matches from it too.
TEST(OdometryPriorCheck, StaleWheelIncrementInAFastTurn) {
  const test::World w = test::room();
  auto run = [&](double check_deg) {
    OdometryParams p;
    p.prior_check_deg = check_deg;
    p.recovery_overlap = 0;  // the correlative retry would also rescue it; test the check alone
    LidarOdometry odo(p, MatcherParams{});
    const common::Pose2 turn(0.1, 0.0, 25 * M_PI / 180);
    common::Pose2 T;
    for (int i = 0; i < 8; ++i, T = T * turn)
      odo.registerFrame(test::castScan(w, T, 180, M_PI), 0.1 * i, i ? std::optional<common::Pose2>(turn) : std::nullopt);
    // Real turn 25 deg, wheel says 1 deg.
    const OdometryResult r =
        odo.registerFrame(test::castScan(w, T, 180, M_PI), 0.8, common::Pose2(0.1, 0.0, 1 * M_PI / 180));
    return std::make_pair(r, T);
  };
  const auto [with, truth] = run(3.0);
  EXPECT_TRUE(with.registered);
  EXPECT_TRUE(with.from_velocity_prior);
  EXPECT_NEAR(common::between(truth, with.T_odom_base).yaw, 0.0, 2e-3);
  const auto [without, truth0] = run(0.0);
  EXPECT_FALSE(without.from_velocity_prior);
  // Without it the match from the wheel prior is lost or wrong (measured: overlap 0.26, not registered).
  EXPECT_TRUE(!without.registered || std::abs(common::between(truth0, without.T_odom_base).yaw) > 0.05);
}
