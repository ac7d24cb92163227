#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "slamnav/common/Error.h"
#include "slamnav/sim/Scenario.h"
#include "slamnav/sim/WorldMap.h"

using namespace slamnav;

namespace {
std::string tempDir() {
  const auto d = std::filesystem::temp_directory_path() / "slamnav_test_scenario";
  std::filesystem::create_directories(d);
  return d.string();
}
std::string write(const std::string& name, const std::string& text) {
  const std::string p = tempDir() + "/" + name;
  std::ofstream(p) << text;
  return p;
}
std::string errorOf(const std::string& path) {
  try {
    sim::loadScenario(path);
  } catch (const common::Error& e) {
    return e.what();
  }
  return "";
}
const std::string kMap = std::string(SLAMNAV_SOURCE_DIR) + "/maps/worlds/open_space.yaml";
}  // namespace

TEST(Scenario, EveryShippedScenarioLoadsStrictlyAndItsMapLoads) {
  int n = 0;
  for (const auto& file : sim::scenarioFiles2D(std::string(SLAMNAV_SOURCE_DIR) + "/scenarios")) {
    SCOPED_TRACE(file);
    const auto s = sim::loadScenario(file, SLAMNAV_MRPT_DATASETS);
    EXPECT_FALSE(s.goals().empty());
    EXPECT_TRUE(std::filesystem::is_regular_file(s.map_path));
    ++n;
  }
  EXPECT_GE(n, 12);
}

TEST(Scenario, ShippedMapsLoadWithTheirSize) {
  const auto world = sim::WorldMap::load(std::string(SLAMNAV_SOURCE_DIR) + "/maps/worlds/large_campus.yaml");
  EXPECT_EQ(world.sizeX(), 2000);
  EXPECT_EQ(world.sizeY(), 2000);
  EXPECT_TRUE(world.isOccupied(0, 0));  // border wall
  EXPECT_TRUE(world.isFree(40, 40));    // the street at (2, 2)
}

TEST(Scenario, AMisspeltKeyIsAClearError) {
  const std::string e = errorOf(write("bad_key.ini", "[scenario]\nmap = " + kMap + "\ngoals = 1 1\ntime_limt_s = 5\n"));
  EXPECT_NE(e.find("bad_key.ini"), std::string::npos) << e;
  EXPECT_NE(e.find("[scenario] time_limt_s"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'time_limit_s'"), std::string::npos) << e;
}

TEST(Scenario, BadValuesSectionsAndMissingMapsAreErrors) {
  const std::string head = "[scenario]\nmap = " + kMap + "\ngoals = 1 1\n";
  EXPECT_NE(errorOf(write("s1.ini", head + "[obstacle.p]\ntype = pedestrian\nwaypoints = 1 2 3\n")).find("waypoints"),
            std::string::npos);
  EXPECT_NE(errorOf(write("s2.ini", head + "[robots]\nradius_m = 1\n")).find("robots"), std::string::npos);
  EXPECT_NE(errorOf(write("s3.ini", head + "expect = fail\n")).find("expect_reason"), std::string::npos);
  EXPECT_NE(errorOf(write("s4.ini", "[scenario]\nmap = nowhere.yaml\ngoals = 1 1\n")).find("file not found"),
            std::string::npos);
  EXPECT_NE(errorOf(write("s5.ini", head + "[robot]\nmax_v_mps = -1\n")).find("out of range"), std::string::npos);
}

TEST(Scenario, ObstaclesAndPosesAreRead) {
  const auto s = sim::loadScenario(write("ok.ini", "[scenario]\nmap = " + kMap +
                                                       "\nstart = 1 2 90\ngoals = 3 4 5 6\n[obstacle.ped]\n"
                                                       "waypoints = 0 0 1 1\n[obstacle.gate]\ntype = door\n"
                                                       "rect = 0 0 1 1\nappear_s = 3\n"));
  EXPECT_NEAR(s.T_world_start().yaw, M_PI / 2, 1e-12);
  ASSERT_EQ(s.goals().size(), 2u);
  EXPECT_EQ(s.goals()[1].x, 5);
  ASSERT_EQ(s.obstacles.size(), 2u);
  EXPECT_EQ(s.obstacles[1].first, "gate");
  EXPECT_TRUE(s.effective.value("obstacle.gate", "appear_s"));
}

TEST(Scenario, RosMapYamlIsReadStrictly) {
  const char pgm[] = "P5\n2 2\n255\n\xff\x00\xff\xff";  // top row: free, occupied
  write("m.pgm", std::string(pgm, sizeof pgm - 1));
  const std::string bad = write("m.yaml", "image: m.pgm\nresolution: 0.1\norigin: [0, 0, 0]\nnegat: 0\n");
  try {
    sim::WorldMap::load(bad);
    FAIL() << "expected an error";
  } catch (const common::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown key 'negat'"), std::string::npos) << e.what();
  }
  const auto world = sim::WorldMap::load(write("m2.yaml", "image: m.pgm\nresolution: 0.1\norigin: [1, 2, 0]\n"));
  EXPECT_EQ(world.sizeX(), 2);
  EXPECT_TRUE(world.isOccupied(1, 1));  // the black pixel is in the top row (max y)
  EXPECT_TRUE(world.isFree(0, 0));
  EXPECT_NEAR(world.cellCenter(0, 0).x(), 1.05, 1e-6);
}

#include "slamnav/sim/OptimalPath.h"
#include "slamnav/sim/Simulator.h"

// Every shipped scenario is what it claims: the start is collision-free, and a
// path for the robot exists exactly when the scenario expects arrival.
TEST(Scenario, ShippedScenariosStartFreeAndAreSolvableExactlyWhenExpected) {
  for (const auto& file : sim::scenarioFiles2D(std::string(SLAMNAV_SOURCE_DIR) + "/scenarios")) {
    SCOPED_TRACE(file);
    const auto s = sim::loadScenario(file, SLAMNAV_MRPT_DATASETS);
    const auto world = sim::WorldMap::load(s.map_path);
    const sim::Simulator sim(world, s.robot, s.odometry, s.lidar, s.movingObstacles(), s.T_world_start());
    EXPECT_FALSE(sim.clearance().in_collision);
    const auto distance = sim::obstacleDistance(world);
    const sim::Shape2 body = s.robot.shape();
    const double radius = body.isCircle() ? body.radius() : -body.signedDistance({0, 0});
    bool solvable = true;
    Eigen::Vector2d from = s.T_world_start().translation();
    for (const auto& g : s.goals()) {
      solvable = solvable && sim::shortestGridPath(world, distance, radius, from, {g.x, g.y}).has_value();
      from = {g.x, g.y};
    }
    EXPECT_EQ(solvable, s.scenario.expect == "arrive");
  }
}
