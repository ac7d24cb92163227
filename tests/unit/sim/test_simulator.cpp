#include <gtest/gtest.h>

#include "TestWorlds.h"
#include "slamnav/sim/Simulator.h"

using namespace slamnav;
using namespace slamnav::sim;

namespace {
Simulator makeSim(const WorldMap& world, std::vector<MovingObstacle> obstacles, const common::Pose2& start) {
  RobotParams robot;
  robot.radius_m = 0.25;
  OdometryNoiseParams odo;
  return Simulator(world, robot, odo, LidarParams{}, std::move(obstacles), start);
}
}  // namespace

TEST(Simulator, ClearanceToAWallAndCollisionWhenDrivenIntoIt) {
  const WorldMap world = test::boxWorld(10, 0.05, 6.0, 0, 7.0, 10);
  Simulator sim = makeSim(world, {}, {4.0, 5.0, 0});
  EXPECT_NEAR(sim.clearance().static_m, 6.0 - 4.0 - 0.25, 0.05);
  EXPECT_FALSE(sim.clearance().in_collision);
  sim.command(1.0, 0);
  while (sim.time() < 4.0 && !sim.clearance().in_collision) sim.step(0.05);
  ASSERT_TRUE(sim.clearance().in_collision);
  EXPECT_EQ(sim.clearance().touching, "map");
  EXPECT_NEAR(sim.robot().T_world_base().x, 6.0 - 0.25, 0.01);
  // Walls are solid: pushing on does not move the robot into the wall.
  const double x_contact = sim.robot().T_world_base().x;
  for (int i = 0; i < 20; ++i) sim.step(0.05);
  EXPECT_LE(sim.robot().T_world_base().x, 6.0 - 0.25 + 0.005);  // creeps at most to touching
  EXPECT_GE(sim.bumps(), 15);
  EXPECT_GT(sim.clearance().static_m, -0.06);
  // Backing away is allowed.
  sim.command(-0.5, 0);
  for (int i = 0; i < 20; ++i) sim.step(0.05);
  EXPECT_LT(sim.robot().T_world_base().x, x_contact - 0.1);
}

TEST(Simulator, DrivingIntoAPedestrianIsACollisionAndItIsInTheScan) {
  const WorldMap world = test::boxWorld(20, 0.05);
  MovingObstacleParams ped;
  ped.waypoints = {8, 5, 8, 5};  // standing still at (8, 5)
  ped.radius_m = 0.3;
  Simulator sim = makeSim(world, {MovingObstacle("ped1", ped)}, {2.0, 5.0, 0});
  const auto scan = sim.scan();
  const size_t ahead = scan->getScanSize() / 2;
  EXPECT_NEAR(scan->getScanRange(ahead), 8.0 - 0.3 - 2.0, 0.05);
  EXPECT_NEAR(sim.clearance().dynamic_m, Simulator::kClearanceSearchM, 1e-9);  // capped: 5.45 m away
  sim.command(1.0, 0);
  while (sim.time() < 10.0 && !sim.clearance().in_collision) sim.step(0.05);
  ASSERT_TRUE(sim.clearance().in_collision);
  EXPECT_EQ(sim.clearance().touching, "ped1");
  EXPECT_NEAR(sim.robot().T_world_base().x, 8.0 - 0.55, 0.06);
}

TEST(Simulator, PolygonFootprintCollidesByItsCorners) {
  const WorldMap world = test::boxWorld(10, 0.05, 6.0, 0, 7.0, 10);
  RobotParams robot;
  robot.footprint = {-0.2, -0.2, 0.6, -0.2, 0.6, 0.2, -0.2, 0.2};
  Simulator sim(world, robot, {}, {}, {}, {5.3, 5.0, 0});  // nose at 5.9, 10 cm from the wall
  EXPECT_NEAR(sim.clearance().static_m, 0.1, 0.05);
  Simulator turned(world, robot, {}, {}, {}, {5.3, 5.0, M_PI});  // tail toward the wall, 0.5 m away
  EXPECT_NEAR(turned.clearance().static_m, 0.5, 0.05);
}

TEST(Simulator, AClosedDoorIsSolid) {
  const WorldMap world = test::boxWorld(20, 0.05);
  MovingObstacleParams door;
  door.type = "door";
  door.waypoints.clear();
  door.rect = {6, 0, 6.2, 20};
  door.appear_s = 1.0;
  Simulator sim = makeSim(world, {MovingObstacle("door", door)}, {2.0, 5.0, 0});
  sim.command(1.0, 0);
  for (int i = 0; i < 200; ++i) sim.step(0.05);
  EXPECT_LE(sim.robot().T_world_base().x, 6.0 - 0.25 + 1e-9);
  EXPECT_GT(sim.bumps(), 0);
  EXPECT_EQ(sim.clearance().touching, "door");
}
