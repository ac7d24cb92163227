// The runner's bookkeeping with scripted navigators (no MRPT navigator):
// outcomes, collisions, path length, timeouts, and the robot interface itself.
#include <gtest/gtest.h>

#include <mrpt/kinematics/CVehicleVelCmd_DiffDriven.h>
#include <mrpt/kinematics/CVehicleVelCmd_Holo.h>
#include <mrpt/maps/CSimplePointsMap.h>

#include <fstream>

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
