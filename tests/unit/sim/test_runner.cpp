// The runner's bookkeeping with scripted navigators (no MRPT navigator):
// outcomes, collisions, path length, timeouts, and the robot interface itself.
#include <gtest/gtest.h>

#include <mrpt/kinematics/CVehicleVelCmd_DiffDriven.h>
#include <mrpt/kinematics/CVehicleVelCmd_Holo.h>
#include <mrpt/maps/CSimplePointsMap.h>

#include <fstream>

#include "slamnav/common/Error.h"
#include "slamnav/sim/ScenarioRunner.h"

using namespace slamnav;
using namespace slamnav::sim;

namespace {

// Drives at a constant twist; reports arrival after `arrive_after` cycles (never if < 0).
class ScriptedNavigator : public NavigatorUnderTest {
 public:
  ScriptedNavigator(mrpt::nav::CRobot2NavInterface& robot, double v, double w, int arrive_after)
      : robot_(robot), v_(v), w_(w), arrive_after_(arrive_after) {}
  std::string name() const override { return "scripted"; }
  void start(const NavRequest&) override {}
  NavStatus step() override {
    mrpt::math::TPose2D pose, odo;
    mrpt::math::TTwist2D vel;
    mrpt::system::TTimeStamp t;
    std::string frame;
    robot_.getCurrentPoseAndSpeeds(pose, vel, t, odo, frame);
    mrpt::kinematics::CVehicleVelCmd_DiffDriven cmd;
    cmd.lin_vel = v_;
    cmd.ang_vel = w_;
    robot_.changeSpeeds(cmd);
    if (arrive_after_ >= 0 && ++cycles_ > arrive_after_) return {NavState::Arrived, ""};
    return {NavState::Running, ""};
  }

 private:
  mrpt::nav::CRobot2NavInterface& robot_;
  double v_, w_;
  int arrive_after_, cycles_ = 0;
};

NavigatorFactory scripted(double v, double w, int arrive_after) {
  return [=](mrpt::nav::CRobot2NavInterface& r) { return std::make_unique<ScriptedNavigator>(r, v, w, arrive_after); };
}

Scenario openScenario(const std::string& extra = "") {
  const std::string path = "/tmp/slamnav_test_runner.ini";
  std::ofstream(path) << "[scenario]\nmap = " << SLAMNAV_SOURCE_DIR
                      << "/maps/worlds/open_space.yaml\nstart = 2 10 0\ngoals = 12 10\ntime_limit_s = 20\n"
                      << "[robot]\nmax_acc_mps2 = 100\n" << extra;
  return loadScenario(path);
}

}  // namespace

TEST(ScenarioRunner, ArrivalIsJudgedOnGroundTruth) {
  // 1 m/s for 10 s from x = 2 reaches the goal at x = 12.
  const auto ok = runScenario(openScenario(), scripted(1.0, 0, 100));
  EXPECT_EQ(ok.outcome, "arrived");
  EXPECT_NEAR(ok.path_length_m, 10.0, 0.15);
  EXPECT_NEAR(*ok.optimal_length_m, 10.0, 0.1);
  EXPECT_EQ(ok.collisions, 0);
  EXPECT_NEAR(ok.max_pose_error_m, 0.0, 1e-12);  // pose_source = ground_truth
  const auto early = runScenario(openScenario(), scripted(1.0, 0, 30));  // claims arrival at x = 5
  EXPECT_EQ(early.outcome, "failed");
  EXPECT_NE(early.reason.find("from the goal"), std::string::npos);
  EXPECT_FALSE(early.expected);
}

TEST(ScenarioRunner, TimeoutAndWallCollisionsAreCounted) {
  // Straight at the east wall (x = 20) and beyond the time budget.
  const auto r = runScenario(openScenario(), scripted(1.0, 0, -1));
  EXPECT_EQ(r.outcome, "timeout");
  EXPECT_EQ(r.collisions, 1);  // one long contact episode
  EXPECT_GT(r.time_in_collision_s, 1.0);
  EXPECT_LT(r.min_clearance_m, 0.01);  // moved up to the contact
  EXPECT_NEAR(r.path_length_m, 20.0 - 0.1 - 0.25 - 2.0, 0.1);  // stopped at the wall
}

TEST(ScenarioRunner, DrivingIntoAPedestrianIsACollision) {
  const auto r = runScenario(openScenario("[obstacle.ped]\nwaypoints = 6 10\nradius_m = 0.3\n"), scripted(1.0, 0, 100));
  EXPECT_EQ(r.collisions, 1);
  EXPECT_LT(r.min_clearance_m, 0.0);  // pedestrians are not solid: the robot drives through
}

TEST(SimRobotInterface, PoseSourcesObstaclesAndCommands) {
  const auto s = openScenario();
  const WorldMap world = WorldMap::load(s.map_path);
  Simulator sim(world, s.robot, s.odometry, s.lidar, {}, {10, 10, 0});
  SimRobotInterface gt(sim, PoseSource::GroundTruth, s.localization);
  mrpt::kinematics::CVehicleVelCmd_DiffDriven cmd;
  cmd.lin_vel = 0.5;
  cmd.ang_vel = 0.2;
  EXPECT_TRUE(gt.changeSpeeds(cmd));
  EXPECT_FALSE(gt.changeSpeeds(mrpt::kinematics::CVehicleVelCmd_Holo()));  // wrong kinematics
  for (int i = 0; i < 50; ++i) sim.step(0.1);
  mrpt::math::TPose2D pose, odo;
  mrpt::math::TTwist2D vel;
  mrpt::system::TTimeStamp t;
  std::string frame;
  gt.getCurrentPoseAndSpeeds(pose, vel, t, odo, frame);
  EXPECT_DOUBLE_EQ(pose.x, sim.robot().T_world_base().x);
  EXPECT_DOUBLE_EQ(odo.x, sim.robot().T_odom_base().x);
  EXPECT_NEAR(vel.omega, 0.2, 1e-9);
  SimRobotInterface odometry(sim, PoseSource::Odometry, s.localization);
  odometry.getCurrentPoseAndSpeeds(pose, vel, t, odo, frame);
  EXPECT_DOUBLE_EQ(pose.x, sim.robot().T_odom_base().x);
  // Obstacles are in the base frame: the east wall is ahead of the robot, within the scan range.
  mrpt::maps::CSimplePointsMap points;
  ASSERT_TRUE(gt.senseObstacles(points, t));
  ASSERT_GT(points.size(), 10u);
  float x, y, z;
  points.getPoint(points.size() / 2, x, y, z);
  EXPECT_LT(std::hypot(x, y), s.lidar.max_range_m + 1e-3);
  EXPECT_NEAR(z, s.lidar.mount_z_m, 1e-6);
}

// The optimal length given the events: distance driven until the event + the
// shortest route from where the robot was on the world after it.
TEST(ScenarioRunner, OptimalLengthGivenADoorClosingMidRun) {
  // A 10 m wall across x = 8..8.3, y = 5..15 appears at t = 2 s; the robot is then at x = 4.
  const std::string door = "[obstacle.door]\ntype = door\nrect = 8 5 8.3 15\nappear_s = 2\n";
  const auto r = runScenario(openScenario(door), scripted(1.0, 0, 30));
  ASSERT_TRUE(r.optimal_length_m && r.static_optimal_length_m);
  // Round the wall's upper end inflated by the 0.25 m radius (+ half a cell): corners (8, 15.3) and (8.3, 15.3).
  const double around = [](Eigen::Vector2d a) {
    return (Eigen::Vector2d(8.0, 15.3) - a).norm() + 0.3 + (Eigen::Vector2d(12, 10) - Eigen::Vector2d(8.3, 15.3)).norm();
  }(Eigen::Vector2d(4, 10));
  EXPECT_NEAR(*r.optimal_length_m, 2.0 + around, 0.3) << r.optimal_basis;
  EXPECT_NE(r.optimal_basis.find("door door closed at 2.0 s"), std::string::npos) << r.optimal_basis;
  // The old reference: the door closed from the start at (2, 10).
  const double static_around = (Eigen::Vector2d(8.0, 15.3) - Eigen::Vector2d(2, 10)).norm() + 0.3 +
                               (Eigen::Vector2d(12, 10) - Eigen::Vector2d(8.3, 15.3)).norm();
  EXPECT_NEAR(*r.static_optimal_length_m, static_around, 0.3);
  EXPECT_GT(*r.optimal_length_m, *r.static_optimal_length_m + 0.4);
  // A door that closes after the run: no event, the straight line.
  const std::string late = "[obstacle.door]\ntype = door\nrect = 8 5 8.3 15\nappear_s = 100\n";
  const auto q = runScenario(openScenario(late), scripted(1.0, 0, 30));
  ASSERT_TRUE(q.optimal_length_m);
  EXPECT_NEAR(*q.optimal_length_m, 10.0, 0.1);
  EXPECT_NEAR(*q.static_optimal_length_m, static_around, 0.3);
  EXPECT_EQ(q.optimal_basis, "from the start");
}

TEST(ScenarioRunner, OptimalLengthGivenAKidnappingStartsAtTheLandingPose) {
  // 1 m/s east from (2, 10); at 3 s carried to (6, 4) heading 45 deg; 2 s more.
  const auto r = runScenario(openScenario("[kidnap]\nat_s = 3\nto = 6 4 45\n"), scripted(1.0, 0, 50));
  ASSERT_TRUE(r.optimal_length_m);
  EXPECT_NEAR(*r.optimal_length_m, 3.0 + std::hypot(6.0, 6.0), 0.15) << r.optimal_basis;
  EXPECT_NEAR(*r.static_optimal_length_m, 10.0, 0.1);
  // The carry is not driven distance: 3 s + 2 s at 1 m/s.
  EXPECT_NEAR(r.path_length_m, 5.0, 0.15);
}

TEST(ScenarioRunner, UnmappedBoxesAreInTheSimulatedWorldOnly) {
  // A box across the straight route: the robot hits it (collision) and the
  // optimal route goes round it; the navigator is told the prior map without it.
  const std::string box = "[unmapped]\nboxes = 6 8 6.5 12\n";
  const WorldMap* seen = nullptr;
  int occupied_in_prior = -1;
  class Probe : public NavigatorUnderTest {
   public:
    Probe(const WorldMap*& seen, int& occ) : seen_(seen), occ_(occ) {}
    std::string name() const override { return "probe"; }
    void start(const NavRequest& req) override {
      seen_ = req.map;
      occ_ = req.map->isOccupied(125, 200);  // (6.25 m, 10 m) at 5 cm cells from the origin
    }
    NavStatus step() override { return {NavState::Failed, "probe"}; }
    const WorldMap*& seen_;
    int& occ_;
  };
  runScenario(openScenario(box), [&](mrpt::nav::CRobot2NavInterface&) {
    return std::make_unique<Probe>(seen, occupied_in_prior);
  });
  EXPECT_NE(seen, nullptr);
  EXPECT_EQ(occupied_in_prior, 0);  // the prior map has no box
  const auto r = runScenario(openScenario(box), scripted(1.0, 0, 100));
  EXPECT_EQ(r.collisions, 1);  // the simulated world has it
  EXPECT_NEAR(r.path_length_m, 6.0 - 0.25 - 2.0 - 0.05, 0.15);
  ASSERT_TRUE(r.optimal_length_m);
  EXPECT_GT(*r.optimal_length_m, 10.3);  // round the box
  const std::string bad = "/tmp/slamnav_test_runner_bad.ini";
  std::ofstream(bad) << "[scenario]\nmap = " << SLAMNAV_SOURCE_DIR
                     << "/maps/worlds/open_space.yaml\nstart = 2 10 0\ngoals = 12 10\n[unmapped]\nboxes = 6 8 5 12\n";
  EXPECT_THROW(loadScenario(bad), common::ConfigError);
}
