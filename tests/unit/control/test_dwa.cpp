#include <gtest/gtest.h>

#include <random>

#include "Scene.h"
#include "slamnav/control/DwaController.h"
#include "slamnav/control/DynamicWindow.h"
#include "slamnav/planning/AStarPlanner.h"
#include "slamnav/planning/PathSmoother.h"

using namespace slamnav;
using namespace slamnav::control;
using common::Pose2;

namespace {
const std::vector<Eigen::Vector2d> kNoScan;

// Independent check of a chosen rollout: centre off inscribed/lethal cells and
// every scan point farther than radius + margin from every pose.
bool rolloutIsFree(const Trajectory& t, const planning::Costmap& cm, const Pose2& T_now,
                   const std::vector<Eigen::Vector2d>& scan_base, double reach) {
  for (const auto& T : t.poses) {
    if (cm.costAt(T.translation()) >= planning::cost::kInscribed) return false;
    for (const auto& p : scan_base)
      if (((T_now * p) - T.translation()).norm() <= reach) return false;
  }
  return true;
}
}  // namespace

TEST(DynamicWindow, RespectsAccelerationAndSpeedLimits) {
  DwaParams p;
  const VelocityWindow w = dynamicWindow({0.45, 0.95}, p);
  EXPECT_NEAR(w.v_lo, 0.37, 1e-12);
  EXPECT_NEAR(w.v_hi, 0.5, 1e-12);  // clipped at max_v
  EXPECT_NEAR(w.w_lo, 0.75, 1e-12);
  EXPECT_NEAR(w.w_hi, 1.0, 1e-12);
  for (const Velocity2& s : sampleWindow(dynamicWindow({0.2, 0.0}, p), p)) {
    EXPECT_LE(std::abs(s.v_mps - 0.2), 0.08 + 1e-12);
    EXPECT_LE(std::abs(s.w_radps), 0.2 + 1e-12);
  }
  const Velocity2 b = brakingCommand({0.3, -0.1}, p);
  EXPECT_NEAR(b.v_mps, 0.22, 1e-12);
  EXPECT_EQ(b.w_radps, 0.0);
}

TEST(Rollout, FollowsTheExactArc) {
  const Trajectory t = rollout(Pose2(1, 2, 0.3), {0.5, 0.5}, 3.0, 0.1);
  ASSERT_EQ(t.poses.size(), 30u);
  // Circle of radius 1 m: after 3 s the heading turned 1.5 rad.
  const Pose2& e = t.poses.back();
  EXPECT_NEAR(e.yaw, 0.3 + 1.5, 1e-9);
  const Eigen::Vector2d centre = Eigen::Vector2d(1, 2) + Eigen::Vector2d(-std::sin(0.3), std::cos(0.3));
  EXPECT_NEAR((e.translation() - centre).norm(), 1.0, 1e-9);
}

TEST(Dwa, NeverPicksACollidingTrajectory) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0, 1);
  const planning::Footprint fp = planning::Footprint::circle(0.25);
  int ok = 0, boxed = 0;
  for (int scene_i = 0; scene_i < 25; ++scene_i) {
    std::vector<Eigen::Vector4d> boxes;
    for (int k = 0; k < 12; ++k) {
      const double x = 1 + 8 * u(rng), y = 1 + 8 * u(rng);
      boxes.push_back({x, y, x + 0.2 + 0.6 * u(rng), y + 0.2 + 0.6 * u(rng)});
    }
    const planning::Costmap cm = scene::costmapOf(scene::boxes(10, 10, boxes), 0.25);
    DwaController dwa({}, {}, fp);
    for (int trial = 0; trial < 12; ++trial) {
      const Pose2 T(1 + 8 * u(rng), 1 + 8 * u(rng), 2 * M_PI * u(rng));
      if (cm.costAt(T.translation()) >= planning::cost::kInscribed) continue;
      std::vector<Eigen::Vector2d> scan;  // a few obstacle points the costmap does not know
      for (int k = 0; k < 30; ++k) {
        const double a = 2 * M_PI * u(rng), r = 0.4 + 1.5 * u(rng);
        scan.emplace_back(r * std::cos(a), r * std::sin(a));
      }
      const Velocity2 current{0.5 * u(rng), 2 * u(rng) - 1};
      const auto path = scene::line(T.translation(), {9 * u(rng) + 0.5, 9 * u(rng) + 0.5});
      const ControlResult r = dwa.computeCommand({T, current, path, cm, scan});
      if (r.status == ControlStatus::NoLegalTrajectory) {
        ++boxed;
        continue;
      }
      ASSERT_EQ(r.status, ControlStatus::Ok);
      EXPECT_TRUE(rolloutIsFree(r.best, cm, T, scan, 0.25 + 0.05)) << "scene " << scene_i << " trial " << trial;
      EXPECT_LE(std::abs(r.cmd.v_mps - current.v_mps), 0.08 + 1e-9);
      EXPECT_LE(std::abs(r.cmd.w_radps - current.w_radps), 0.2 + 1e-9);
      ++ok;
    }
  }
  EXPECT_GT(ok, 100);
  EXPECT_GT(boxed, 0);  // dense enough that some states have no way out
}

TEST(Dwa, AcceleratesAlongAStraightPath) {
  const planning::Costmap cm = scene::costmapOf(scene::boxes(10, 4, {}), 0.25);
  DwaController dwa({}, {}, planning::Footprint::circle(0.25));
  const auto path = scene::line({1, 2}, {9, 2});
  const ControlResult r = dwa.computeCommand({Pose2(1, 2, 0), {0.2, 0.0}, path, cm, kNoScan});
  ASSERT_EQ(r.status, ControlStatus::Ok);
  EXPECT_NEAR(r.cmd.v_mps, 0.28, 1e-9);
  EXPECT_NEAR(r.cmd.w_radps, 0.0, 1e-9);
}

TEST(Dwa, TurnsTowardsAPathBehind) {
  const planning::Costmap cm = scene::costmapOf(scene::boxes(10, 4, {}), 0.25);
  DwaController dwa({}, {}, planning::Footprint::circle(0.25));
  const auto path = scene::line({5, 2}, {1, 2});
  Pose2 T(5, 2, 0.2);
  Velocity2 v{0, 0};
  for (int k = 0; k < 40; ++k) {
    v = dwa.computeCommand({T, v, path, cm, kNoScan}).cmd;
    T = scene::drive(T, v, 0.1);
  }
  EXPECT_GT(std::abs(common::wrapAngle(T.yaw)), 2.0);  // turned round (left, the shorter way)
}

TEST(Dwa, RawScanPointStopsForwardMotion) {
  const planning::Costmap cm = scene::costmapOf(scene::boxes(10, 4, {}), 0.25);
  DwaController dwa({}, {}, planning::Footprint::circle(0.25));
  const auto path = scene::line({1, 2}, {9, 2});
  // An obstacle 0.45 m ahead that only the scan sees (e.g. a chair leg).
  const ControlResult r = dwa.computeCommand({Pose2(1, 2, 0), {0.3, 0.0}, path, cm, {{0.45, 0.0}}});
  ASSERT_TRUE(r.status == ControlStatus::Ok || r.status == ControlStatus::NoLegalTrajectory);
  if (r.status == ControlStatus::Ok) {
    EXPECT_NE(r.cmd.w_radps, 0.0);
  }
  EXPECT_LT(r.cmd.v_mps, 0.3);
}

TEST(Dwa, BoxedInReportsNoLegalTrajectoryAndBrakes) {
  const planning::Costmap cm = scene::costmapOf(scene::boxes(6, 6, {}), 0.25);
  DwaController dwa({}, {}, planning::Footprint::circle(0.25));
  std::vector<Eigen::Vector2d> ring;
  for (int k = 0; k < 72; ++k) ring.emplace_back(0.32 * std::cos(k * M_PI / 36), 0.32 * std::sin(k * M_PI / 36));
  const ControlResult r = dwa.computeCommand({Pose2(3, 3, 0), {0.2, 0.3}, scene::line({3, 3}, {5, 3}), cm, ring});
  EXPECT_EQ(r.status, ControlStatus::NoLegalTrajectory);
  EXPECT_NEAR(r.cmd.v_mps, 0.12, 1e-9);
  EXPECT_NEAR(r.cmd.w_radps, 0.1, 1e-9);
}

TEST(Dwa, ClosedLoopFollowsAPlannedPathWithoutContact) {
  // 12 x 6 m room with a wall and a box between start and goal.
  const auto grid = scene::boxes(12, 6, {{0, 0, 12, 0.1}, {0, 5.9, 12, 6}, {0, 0, 0.1, 6}, {11.9, 0, 12, 6},
                                          {5, 0, 5.3, 3.8}, {8, 3, 8.6, 3.6}});
  const planning::Costmap cm = scene::costmapOf(grid, 0.25);
  const auto plan = planning::AStarPlanner().plan(cm, {1, 1}, {10.5, 1});
  ASSERT_TRUE(plan.ok());
  const auto path = planning::smoothPath(plan.points, cm, {}).points;
  DwaController dwa({}, {}, planning::Footprint::circle(0.25));
  Pose2 T(1, 1, M_PI / 2);
  Velocity2 v;
  int k = 0;
  for (; k < 900 && (T.translation() - path.back()).norm() > 0.2; ++k) {
    const ControlResult r = dwa.computeCommand({T, v, path, cm, kNoScan});
    ASSERT_EQ(r.status, ControlStatus::Ok) << "step " << k;
    v = r.cmd;
    T = scene::drive(T, v, 0.1);
    ASSERT_LT(cm.costAt(T.translation()), planning::cost::kInscribed) << "contact at step " << k;
  }
  EXPECT_LE((T.translation() - path.back()).norm(), 0.2) << "stuck at " << T.x << ", " << T.y;
  EXPECT_LT(k * 0.1, 60.0);
}

TEST(Dwa, PolygonFootprintNeverTouchesAnObstacle) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0, 1);
  const planning::Footprint fp = planning::Footprint::polygon({{0.4, 0.2}, {-0.2, 0.2}, {-0.2, -0.2}, {0.4, -0.2}});
  planning::InflationParams ip;
  ip.inflation_radius_m = 0.8;
  int ok = 0;
  for (int scene_i = 0; scene_i < 15; ++scene_i) {
    std::vector<Eigen::Vector4d> boxes;
    for (int k = 0; k < 14; ++k) {
      const double x = 1 + 8 * u(rng), y = 1 + 8 * u(rng);
      boxes.push_back({x, y, x + 0.1 + 0.5 * u(rng), y + 0.1 + 0.5 * u(rng)});
    }
    const auto grid = scene::boxes(10, 10, boxes);
    const planning::Costmap cm = buildStaticCostmap(grid, fp, ip);
    DwaController dwa({}, {}, fp);
    for (int trial = 0; trial < 12; ++trial) {
      const Pose2 T(1 + 8 * u(rng), 1 + 8 * u(rng), 2 * M_PI * u(rng));
      const Velocity2 current{0.5 * u(rng), 2 * u(rng) - 1};
      const auto path = scene::line(T.translation(), {9 * u(rng) + 0.5, 9 * u(rng) + 0.5});
      const ControlResult r = dwa.computeCommand({T, current, path, cm, kNoScan});
      if (r.status != ControlStatus::Ok) continue;
      ++ok;
      for (const Pose2& P : r.best.poses)  // every footprint edge, sampled at 1 cm, on no occupied cell
        for (std::size_t i = 0; i < 4; ++i) {
          const Eigen::Vector2d a = P * fp.vertices()[i], b = P * fp.vertices()[(i + 1) % 4];
          for (int s = 0; s <= 60; ++s) {
            const Eigen::Vector2i c = grid.geometry.worldToCell(a + (b - a) * (s / 60.0));
            ASSERT_TRUE(grid.geometry.inBounds(c) && grid.at(c.x(), c.y()) < 50)
                << "scene " << scene_i << " trial " << trial << " cell " << c.transpose() << " pose " << P.x << " "
                << P.y << " " << P.yaw << " centre cost " << int(cm.costAt(P.translation())) << " threshold "
                << int(cm.circumscribed_cost) << " edge cost " << (grid.geometry.inBounds(c) ? int(cm.at(c.x(), c.y())) : -1);
          }
        }
    }
  }
  EXPECT_GT(ok, 60);
}

#include "slamnav/control/GoalChecker.h"
#include "slamnav/control/RotateInPlace.h"

TEST(Dwa, ApproachThenRotateInPlaceReachesTheGoalPose) {
  const planning::Costmap cm = scene::costmapOf(scene::boxes(8, 4, {}), 0.25);
  const auto path = scene::line({1, 2}, {6, 2});
  const Pose2 goal(6, 2, M_PI / 2);  // arrive facing +y: needs the final turn
  DwaController dwa({}, {}, planning::Footprint::circle(0.25));
  GoalChecker checker;
  Pose2 T(1, 2, 0);
  Velocity2 v;
  GoalState state = GoalState::Approaching;
  int k = 0, rotating_cycles = 0;
  for (; k < 400 && state != GoalState::Reached; ++k) {
    state = checker.update(T, goal);
    if (state == GoalState::Approaching) {
      v = dwa.computeCommand({T, v, path, cm, kNoScan}).cmd;
    } else if (state == GoalState::RotatingToGoalYaw) {
      v = rotateTowards(GoalChecker::yawError(T, goal), v, {});
      ++rotating_cycles;
    } else {
      v = {};
    }
    T = scene::drive(T, v, 0.1);
  }
  ASSERT_EQ(state, GoalState::Reached) << T.x << " " << T.y << " " << T.yaw;
  EXPECT_LE((T.translation() - goal.translation()).norm(), 0.25 + 0.15);
  EXPECT_LE(std::abs(GoalChecker::yawError(T, goal)), 10.0 * M_PI / 180);
  EXPECT_GT(rotating_cycles, 5);
  EXPECT_LT(k * 0.1, 25.0);
}

namespace {
// A 1 m/s robot with the shipped window (2 s rollouts, 16 x 21 samples, 1.5 m carrot).
DwaParams fastRobot() {
  DwaParams p;
  p.max_v_mps = 1.0, p.acc_v_mps2 = 1.0, p.max_w_radps = M_PI / 2, p.acc_w_radps2 = M_PI;
  p.sim_time_s = 2.0, p.v_samples = 16;
  return p;
}
CriticParams shippedCritics() {
  CriticParams c;
  c.path_distance_weight = 0.6;
  return c;
}
}  // namespace

// The path and goal critics look as far as the fastest rollout reaches: a robot
// at its top speed on a straight path keeps it (they used to stop at the 1.5 m
// carrot, which held a 1 m/s robot at 0.77 m/s with 2 s rollouts).
TEST(Dwa, FastRobotKeepsItsTopSpeedOnAStraightPath) {
  const planning::Costmap cm = scene::costmapOf(scene::boxes(20, 4, {}), 0.25);
  for (const char* metric : {"grid"}) {  // the shipped metric (euclidean keeps its 1.5 m carrot)
    CriticParams c = shippedCritics();
    c.goal_distance_metric = metric;
    DwaController dwa(fastRobot(), c, planning::Footprint::circle(0.25));
    const auto path = scene::line({1, 2}, {19, 2});
    const planning::GridDistanceField field = planning::distanceFromGoal(cm, path.back(), false, {0, 0}, {20, 4});
    Pose2 T(1, 2, 0);
    Velocity2 v{0.0, 0.0};
    for (int k = 0; k < 40; ++k) {  // 4 s from standstill
      const ControlResult r = dwa.computeCommand({T, v, path, cm, kNoScan, &field});
      ASSERT_EQ(r.status, ControlStatus::Ok);
      v = r.cmd;
      T = scene::drive(T, v, 0.1);
    }
    EXPECT_GE(v.v_mps, 0.99) << metric;
    EXPECT_NEAR(T.y, 2.0, 0.02) << metric;
  }
}

// Near the goal a rollout is scored up to its pose nearest the goal: the robot
// does not creep in at (distance left) / sim_time but arrives at speed (the
// navigator's approach cap is what brakes it).
TEST(Dwa, DoesNotCreepTowardsAGoalWithinTheHorizon) {
  const planning::Costmap cm = scene::costmapOf(scene::boxes(10, 4, {}), 0.25);
  DwaController dwa(fastRobot(), shippedCritics(), planning::Footprint::circle(0.25));
  const auto path = scene::line({1, 2}, {5, 2});
  Pose2 T(4, 2, 0);  // 1 m before the goal at 0.8 m/s
  const ControlResult r = dwa.computeCommand({T, {0.8, 0.0}, path, cm, kNoScan});
  ASSERT_EQ(r.status, ControlStatus::Ok);
  EXPECT_GE(r.cmd.v_mps, 0.8);  // was 0.7: the 2 s rollouts overshot the goal and the critics slowed it
  Velocity2 v{0.8, 0.0};
  double t = 0;
  for (; t < 5 && (T.translation() - path.back()).norm() > 0.3; t += 0.1) {
    v = dwa.computeCommand({T, v, path, cm, kNoScan}).cmd;
    T = scene::drive(T, v, 0.1);
  }
  EXPECT_LT(t, 1.2);  // 0.7 m at ~0.8 m/s
}

// A robot that has drifted into the inflation band next to a wall (every
// rollout "collides" with the inscribed zone): without the escape pass DWA
// brakes into recoveries; with it the exact footprint finds a legal rollout that
// touches no lethal cell and no scan point within the escape margin.
TEST(Dwa, EscapePassDrivesOutOfTheInscribedBand) {
  const auto grid = scene::boxes(8, 4, {{0, 0, 8, 1.0}});  // wall up to y = 1
  const planning::Costmap cm = scene::costmapOf(grid, 0.325);  // the navigator's planning inflation
  const Pose2 T(3, 1.27, 0.0);  // centre 0.295 m from the wall cells: inside the 0.325 m inscribed band
  ASSERT_GE(cm.costAt(T.translation()), planning::cost::kInscribed);
  std::vector<Eigen::Vector2d> scan;
  for (double x = -2; x <= 2; x += 0.05) scan.emplace_back(x, -0.27);  // the wall in the base frame
  const auto path = scene::line({3, 1.27}, {7, 1.8});
  DwaParams strict = fastRobot();
  const ControlResult stuck = DwaController(strict, shippedCritics(), planning::Footprint::circle(0.25))
                                  .computeCommand({T, {0.2, 0.0}, path, cm, scan});
  EXPECT_EQ(stuck.status, ControlStatus::NoLegalTrajectory);
  DwaParams escape = strict;
  escape.escape_scan_margin_m = 0.02;
  const ControlResult r = DwaController(escape, shippedCritics(), planning::Footprint::circle(0.25))
                              .computeCommand({T, {0.2, 0.0}, path, cm, scan});
  ASSERT_EQ(r.status, ControlStatus::Ok);
  EXPECT_TRUE(r.escaped);
  for (const Pose2& P : r.best.poses) {
    EXPECT_GT(P.y - 1.0, 0.25) << "footprint on the wall at x " << P.x;
    for (const auto& p : scan) EXPECT_GT(((T * p) - P.translation()).norm(), 0.25 + 0.02 - 1e-9);
  }
  // A pose really touching the wall stays illegal in both passes.
  const Pose2 touching(3, 1.2, 0.0);
  std::vector<Eigen::Vector2d> near;
  for (double x = -2; x <= 2; x += 0.05) near.emplace_back(x, -0.2);
  const ControlResult none = DwaController(escape, shippedCritics(), planning::Footprint::circle(0.25))
                                 .computeCommand({touching, {0.0, 0.0}, path, cm, near});
  EXPECT_EQ(none.status, ControlStatus::NoLegalTrajectory);
}
