// NavigatorCore's state machine on tiny inline worlds, with an ideal unicycle
// and an ideal scan: no MRPT, no simulator.
#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>
#include <limits>

#include <cstdio>

#include "slamnav/config/Loader.h"
#include "slamnav/navigation/NavigatorCore.h"

using namespace slamnav;
using namespace slamnav::navigation;

namespace {

// 10 m x 10 m room with walls, 5 cm cells.
planning::OccupancyGrid room() {
  planning::GridGeometry g;
  g.width = g.height = 200;
  planning::OccupancyGrid m(g, planning::OccupancyGrid::kFree);
  for (int i = 0; i < 200; ++i)
    for (int k : {0, 1, 198, 199}) m.at(i, k) = m.at(k, i) = planning::OccupancyGrid::kOccupied;
  return m;
}

void box(planning::OccupancyGrid& m, double x0, double y0, double x1, double y1, bool hollow = false) {
  const auto a = m.geometry.worldToCell({x0, y0}), b = m.geometry.worldToCell({x1, y1});
  for (int y = a.y(); y <= b.y(); ++y)
    for (int x = a.x(); x <= b.x(); ++x)
      if (!hollow || y <= a.y() + 1 || y >= b.y() - 1 || x <= a.x() + 1 || x >= b.x() - 1)
        m.at(x, y) = planning::OccupancyGrid::kOccupied;
}

// Echo points in the base frame of a 360-beam scan of `world` (ray marching).
std::vector<Eigen::Vector2d> scan(const planning::OccupancyGrid& world, const common::Pose2& T) {
  std::vector<Eigen::Vector2d> pts;
  for (int k = 0; k < 360; ++k) {
    const double a = k * M_PI / 180;
    const Eigen::Vector2d dir(std::cos(T.yaw + a), std::sin(T.yaw + a));
    for (double d = 0.05; d < 8.0; d += 0.025) {
      const auto c = world.geometry.worldToCell(T.translation() + d * dir);
      if (!world.geometry.inBounds(c) || world.at(c.x(), c.y()) >= 50) {
        pts.emplace_back(d * std::cos(a), d * std::sin(a));
        break;
      }
    }
  }
  return pts;
}

struct Drive {
  std::vector<NavPhase> phases;  ///< distinct phases in order of appearance
  NavOutput last;
  common::Pose2 T;
  int contacts = 0;
  double t_s = 0;  ///< when the drive ended
};

// Closed loop at 10 Hz; `moves` = false gives a robot that ignores commands.
Drive drive(NavigatorCore& nav, const planning::OccupancyGrid& world, common::Pose2 T, double max_s,
            bool moves = true) {
  Drive d;
  control::Velocity2 v;
  const planning::Footprint fp = planning::Footprint::circle(0.25);
  for (double t = 0; t < max_s; t += 0.1) {
    d.last = nav.step({t, T, v, scan(world, T)});
    if (d.phases.empty() || d.phases.back() != d.last.phase) d.phases.push_back(d.last.phase);
    d.t_s = t;
    if (d.last.phase == NavPhase::Arrived || d.last.phase == NavPhase::Failed) break;
    if (!moves) continue;
    v = d.last.cmd;
    T = control::rollout(T, v, 0.1, 0.1).poses.back();
    for (const auto& p : scan(world, T)) d.contacts += fp.contains(p) ? 1 : 0;
  }
  d.T = T;
  return d;
}

NavigatorConfig fastConfig() {
  NavigatorConfig c;
  c.dwa.max_v_mps = 0.8;
  return c;
}

}  // namespace

TEST(NavigatorCore, IdleThenPlanningThenFollowingThenArrived) {
  const auto world = room();
  NavigatorCore nav(fastConfig(), world, planning::Footprint::circle(0.25));
  EXPECT_EQ(nav.phase(), NavPhase::Idle);
  EXPECT_EQ(nav.step({0, {}, {}, {}}).phase, NavPhase::Idle);
  nav.setGoals({{Eigen::Vector2d(8, 8), 0.25}});
  EXPECT_EQ(nav.phase(), NavPhase::Planning);
  const Drive d = drive(nav, world, common::Pose2(2, 2, 0), 60);
  ASSERT_EQ(d.last.phase, NavPhase::Arrived) << toString(d.last.reason) << " " << d.last.detail;
  EXPECT_EQ(d.phases.front(), NavPhase::Following);  // planned in the first cycle
  EXPECT_LE((d.T.translation() - Eigen::Vector2d(8, 8)).norm(), 0.25);
  EXPECT_EQ(d.contacts, 0);
  EXPECT_EQ(nav.stats().plans, 1);
  EXPECT_EQ(nav.step({100, d.T, {}, {}}).cmd.v_mps, 0.0);  // terminal phases stay put
}

TEST(NavigatorCore, VisitsGoalsInOrder) {
  const auto world = room();
  NavigatorCore nav(fastConfig(), world, planning::Footprint::circle(0.25));
  nav.setGoals({{Eigen::Vector2d(8, 2), 0.3}, {Eigen::Vector2d(8, 8), 0.3}});
  const Drive d = drive(nav, world, common::Pose2(2, 2, 0), 80);
  ASSERT_EQ(d.last.phase, NavPhase::Arrived) << d.last.detail;
  EXPECT_GE(nav.stats().plans, 2);
}

TEST(NavigatorCore, TypedFailures) {
  auto world = room();
  box(world, 4, 4, 6, 6);          // solid block
  box(world, 7, 7, 9.5, 9.5, true);  // closed room
  const planning::Footprint fp = planning::Footprint::circle(0.25);
  struct Case {
    common::Pose2 start;
    Eigen::Vector2d goal;
    FailureReason reason;
  };
  for (const Case& c : {Case{{2, 2, 0}, {5, 5}, FailureReason::GoalOccupied},
                        Case{{5, 5, 0}, {2, 2}, FailureReason::StartOccupied},
                        Case{{2, 2, 0}, {8.2, 8.2}, FailureReason::NoPath}}) {
    NavigatorCore nav(fastConfig(), world, fp);
    nav.setGoals({{c.goal, 0.3}});
    const NavOutput out = nav.step({0, c.start, {}, {}});
    EXPECT_EQ(out.phase, NavPhase::Failed);
    EXPECT_EQ(out.reason, c.reason) << toString(out.reason) << ": " << out.detail;
    EXPECT_EQ(out.cmd.v_mps, 0.0);
  }
}

// Arrival after a blocked-path replan is checked on scenarios/blocked_replan.ini;
// here the trigger: an unmapped wall seen by the scan makes the path blocked,
// the navigator replans and the new path goes round the wall's end (the end
// face is not seen yet, so the path may still graze it: the next checks fix that).
TEST(NavigatorCore, ReplansWhenTheScanShowsTheWayBlocked) {
  const auto prior = room();
  auto world = prior;
  box(world, 0, 4.9, 6.0, 5.1);  // a wall the map does not have, gap on the right
  NavigatorCore nav(fastConfig(), prior, planning::Footprint::circle(0.25));
  nav.setGoals({{Eigen::Vector2d(3, 8), 0.3}});
  const Drive d = drive(nav, world, common::Pose2(3, 2, M_PI / 2), 5);
  EXPECT_NE(d.last.phase, NavPhase::Failed) << d.last.detail;
  EXPECT_GE(nav.stats().blocked_replans, 1);
  EXPECT_EQ(d.contacts, 0);
  double max_x = 0;
  for (const auto& p : nav.path()) max_x = std::max(max_x, p.x());
  EXPECT_GT(max_x, 6.0);  // round the wall's end
}

TEST(NavigatorCore, RobotThatDoesNotMoveEndsStuckAfterTimeLimitedRecoveries) {
  const auto world = room();
  NavigatorConfig c = fastConfig();
  c.progress.time_allowance_s = 1.0;
  c.navigator.max_recoveries = 2;
  c.rotate_recovery.time_limit_s = 1.0;
  c.backup_recovery.time_limit_s = 1.0;
  NavigatorCore nav(c, world, planning::Footprint::circle(0.25));
  nav.setGoals({{Eigen::Vector2d(8, 8), 0.3}});
  const Drive d = drive(nav, world, common::Pose2(2, 2, 0), 30, /*moves=*/false);
  EXPECT_EQ(d.last.phase, NavPhase::Failed);
  EXPECT_EQ(d.last.reason, FailureReason::Stuck) << d.last.detail;
  EXPECT_EQ(nav.stats().recoveries, 2);
  EXPECT_NE(std::find(d.phases.begin(), d.phases.end(), NavPhase::Recovering), d.phases.end());
}

// With the shipped settings a base that ignores every command is reported
// stuck (typed) after the first no-progress window and two stalled recoveries:
// 10 s + 2 s + 10 s + 2 s, not after 6 full recovery cycles (was 67 s measured).
TEST(NavigatorCore, BaseThatDoesNotMoveIsReportedStuckWithinHalfAMinute) {
  config::Loader l(config::IniFile::load(std::string(SLAMNAV_SOURCE_DIR) + "/ini/navigate.ini"));
  const NavigatorConfig c = loadNavigatorConfig(l);
  const auto world = room();
  NavigatorCore nav(c, world, planning::Footprint::circle(0.25));
  nav.setGoals({{Eigen::Vector2d(8, 8), 0.3}});
  const Drive d = drive(nav, world, common::Pose2(2, 2, 0.8), 120, /*moves=*/false);
  ASSERT_EQ(d.last.phase, NavPhase::Failed);
  EXPECT_EQ(d.last.reason, FailureReason::Stuck) << d.last.detail;
  EXPECT_NE(d.last.detail.find("did not move"), std::string::npos) << d.last.detail;
  EXPECT_EQ(nav.stats().recoveries, 2);
  EXPECT_GT(d.t_s, c.progress.time_allowance_s);
  EXPECT_LT(d.t_s, 2 * (c.progress.time_allowance_s + c.navigator.recovery_stall_s) + 1.0);
  // Without the stall rule the same base is reported only after max_recoveries full cycles.
  NavigatorConfig old = c;
  old.navigator.max_stalled_recoveries = 0;
  NavigatorCore slow(old, world, planning::Footprint::circle(0.25));
  slow.setGoals({{Eigen::Vector2d(8, 8), 0.3}});
  const Drive e = drive(slow, world, common::Pose2(2, 2, 0.8), 200, /*moves=*/false);
  ASSERT_EQ(e.last.reason, FailureReason::Stuck) << e.last.detail;
  EXPECT_GT(e.t_s, 2 * d.t_s);
  std::printf("base that does not move: stuck after %.1f s (without the stall rule %.1f s)\n", d.t_s, e.t_s);
}

TEST(NavigatorCore, RequestTimeLimit) {
  const auto world = room();
  NavigatorConfig c = fastConfig();
  c.navigator.time_limit_s = 2.0;
  NavigatorCore nav(c, world, planning::Footprint::circle(0.25));
  nav.setGoals({{Eigen::Vector2d(8, 8), 0.3}});
  const Drive d = drive(nav, world, common::Pose2(2, 2, 0), 10);
  EXPECT_EQ(d.last.phase, NavPhase::Failed);
  EXPECT_EQ(d.last.reason, FailureReason::TimedOut);
}

// A long polygon robot in a corridor narrower than its length: turning to a
// goal heading across the corridor would hit the walls, so the navigator
// fails (typed) instead of rotating into them; along the corridor it arrives.
TEST(NavigatorCore, GoalHeadingNeverTurnsAPolygonIntoAWall) {
  auto world = room();
  box(world, 0, 0, 9.95, 4.55);  // corridor 4.55 < y < 5.45 (0.9 m wide)
  box(world, 0, 5.45, 9.95, 9.95);
  const planning::Footprint fp = planning::Footprint::polygon(
      {Eigen::Vector2d(0.6, 0.2), Eigen::Vector2d(-0.6, 0.2), Eigen::Vector2d(-0.6, -0.2), Eigen::Vector2d(0.6, -0.2)});
  for (const double goal_yaw : {M_PI / 2, M_PI}) {
    NavigatorCore nav(fastConfig(), world, fp);
    Goal g{Eigen::Vector2d(6, 5), 0.3, std::nullopt};
    g.yaw_rad = goal_yaw;
    nav.setGoals({g});
    const Drive d = drive(nav, world, common::Pose2(3, 5, 0), 20);
    EXPECT_EQ(d.last.phase, NavPhase::Failed) << d.last.detail;
    EXPECT_EQ(d.last.reason, FailureReason::Stuck) << d.last.detail;
    EXPECT_NE(d.last.detail.find("goal heading"), std::string::npos) << d.last.detail;
  }
  NavigatorCore nav(fastConfig(), world, fp);  // heading along the corridor: no turn needed
  Goal g{Eigen::Vector2d(6, 5), 0.3, std::nullopt};
  g.yaw_rad = 0.0;
  nav.setGoals({g});
  const Drive d = drive(nav, world, common::Pose2(3, 5, 0), 20);
  EXPECT_EQ(d.last.phase, NavPhase::Arrived) << d.last.detail;
}

// Behaviour while the localizer is lost (NavInput::pose_valid = false): brake,
// spin in place, replan from the relocalized pose, or fail as localization lost.
TEST(NavigatorCore, LostThenRelocalizedSpinsThenReplansAndArrives) {
  const auto world = room();
  NavigatorConfig c = fastConfig();
  c.navigator.lost_rotate_w_radps = 0.5;
  NavigatorCore nav(c, world, planning::Footprint::circle(0.25));
  nav.setGoals({{Eigen::Vector2d(8, 8), 0.25}});
  common::Pose2 T(2, 2, 0);
  control::Velocity2 v;
  double t = 0;
  for (; t < 2.0; t += 0.1) {  // under way
    const NavOutput out = nav.step({t, T, v, scan(world, T)});
    ASSERT_EQ(out.phase, NavPhase::Following) << out.detail;
    v = out.cmd;
    T = control::rollout(T, v, 0.1, 0.1).poses.back();
  }
  ASSERT_GT(v.v_mps, 0.2);
  // Carried away (to a pose the navigator is not told): lost for 4 s.
  T = common::Pose2(7, 2, M_PI / 2);
  double max_w = 0;
  bool braked_first = false;
  for (const double t_lost = t; t < t_lost + 4.0; t += 0.1) {
    NavInput in{t, common::Pose2(), v, scan(world, T)};
    in.pose_valid = false;
    const NavOutput out = nav.step(in);
    ASSERT_EQ(out.phase, NavPhase::Relocalizing) << out.detail;
    if (t < t_lost + 0.05) braked_first = out.cmd.v_mps < v.v_mps && std::abs(out.cmd.w_radps) < 0.21;
    EXPECT_LE(out.cmd.v_mps, v.v_mps + 1e-9);  // never speeds up while lost
    max_w = std::max(max_w, std::abs(out.cmd.w_radps));
    v = out.cmd;
    T = control::rollout(T, v, 0.1, 0.1).poses.back();
  }
  EXPECT_TRUE(braked_first);
  EXPECT_NEAR(v.v_mps, 0.0, 1e-9);             // stopped ...
  EXPECT_NEAR(max_w, 0.5, 1e-6);               // ... and spinning at lost_rotate_w_radps
  EXPECT_EQ(nav.stats().lost_episodes, 1);
  EXPECT_NEAR(nav.stats().time_lost_s, 3.9, 0.15);
  const int plans_before = nav.stats().plans;
  // Relocalized: replans from the true pose and arrives.
  const Drive d = drive(nav, world, T, 60);
  ASSERT_EQ(d.last.phase, NavPhase::Arrived) << d.last.detail;
  EXPECT_GT(nav.stats().plans, plans_before);
  EXPECT_EQ(d.contacts, 0);
  EXPECT_EQ(d.phases.front(), NavPhase::Following);
}

TEST(NavigatorCore, LostBeyondTheLimitFailsAsLocalizationLost) {
  const auto world = room();
  NavigatorConfig c = fastConfig();
  c.navigator.lost_timeout_s = 3.0;
  NavigatorCore nav(c, world, planning::Footprint::circle(0.25));
  nav.setGoals({{Eigen::Vector2d(8, 8), 0.25}});
  const common::Pose2 T(5, 5, 0);
  NavOutput out;
  double t = 0;
  for (; t < 10 && out.phase != NavPhase::Failed; t += 0.1) {
    NavInput in{t, common::Pose2(), out.cmd, scan(world, T)};
    in.pose_valid = false;
    out = nav.step(in);
  }
  EXPECT_EQ(out.phase, NavPhase::Failed);
  EXPECT_EQ(out.reason, FailureReason::LocalizationLost) << out.detail;
  EXPECT_EQ(toString(out.reason), "localization lost");
  EXPECT_NEAR(t, 3.1, 0.15);  // fails just after the limit, not at once, not later
  EXPECT_EQ(out.cmd.v_mps, 0.0);
  EXPECT_EQ(out.cmd.w_radps, 0.0);
}

// A long polygon between two close walls: spinning would sweep it into them,
// so while lost it stands still instead.
TEST(NavigatorCore, LostPolygonRobotNeverSpinsIntoAWall) {
  auto world = room();
  box(world, 0, 0, 9.95, 4.65);  // corridor 4.65 < y < 5.35 (0.7 m wide)
  box(world, 0, 5.35, 9.95, 9.95);
  const planning::Footprint fp = planning::Footprint::polygon(
      {Eigen::Vector2d(0.6, 0.2), Eigen::Vector2d(-0.6, 0.2), Eigen::Vector2d(-0.6, -0.2), Eigen::Vector2d(0.6, -0.2)});
  NavigatorCore nav(fastConfig(), world, fp);
  nav.setGoals({{Eigen::Vector2d(8, 5), 0.3}});
  const common::Pose2 T(3, 5, 0);
  for (double t = 0; t < 3; t += 0.1) {
    NavInput in{t, common::Pose2(), {}, scan(world, T)};
    in.pose_valid = false;
    const NavOutput out = nav.step(in);
    ASSERT_EQ(out.phase, NavPhase::Relocalizing);
    EXPECT_EQ(out.cmd.w_radps, 0.0);
    EXPECT_EQ(out.cmd.v_mps, 0.0);
  }
}
