// End-to-end check of the robot interface: MRPT's reactive navigator, talking
// only through SimRobotInterface, reaches the goal of the open-space scenario.
#include <gtest/gtest.h>

#include <mrpt/io/CFileGZInputStream.h>
#include <mrpt/obs/CObservationRobotPose.h>
#include <mrpt/serialization/CArchive.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "slamnav/sim/MrptReactiveNavigator.h"
#include "slamnav/sim/ScenarioRunner.h"

using namespace slamnav;

TEST(MrptReactiveNavigator, ReachesTheGoalInOpenSpaceThroughOurInterface) {
  const auto scenario = sim::loadScenario(std::string(SLAMNAV_SOURCE_DIR) + "/scenarios/open_space.ini");
  const auto out = (std::filesystem::temp_directory_path() / "slamnav_test_mrpt_nav").string();
  sim::RunOptions o;
  o.output_dir = out;
  sim::MrptReactiveOptions nav;
  nav.ptg_cache_dir = std::filesystem::temp_directory_path().string();
  const auto r = sim::runScenario(scenario, sim::mrptReactiveFactory(nav), o);
  EXPECT_EQ(r.outcome, "arrived") << r.reason;
  EXPECT_TRUE(r.expected);
  EXPECT_LT(r.final_goal_error_m, scenario.scenario.goal_tolerance_m + 0.1);
  EXPECT_EQ(r.collisions, 0);
  ASSERT_TRUE(r.pathRatio());
  EXPECT_LT(*r.pathRatio(), 1.3);
  EXPECT_GT(*r.pathRatio(), 0.95);
  EXPECT_LT(r.time_s, scenario.scenario.time_limit_s);
  // The rawlog replays: scans, odometry and ground truth for every cycle.
  mrpt::io::CFileGZInputStream f(out + "/run.rawlog");
  auto arch = mrpt::serialization::archiveFrom(f);
  int ground_truth = 0, total = 0;
  try {
    for (;;) {
      auto obj = arch.ReadObject();
      ++total;
      if (std::dynamic_pointer_cast<mrpt::obs::CObservationRobotPose>(obj)) ++ground_truth;
    }
  } catch (const std::exception&) {  // end of file
  }
  EXPECT_EQ(ground_truth, r.cycles);
  EXPECT_EQ(total, 3 * r.cycles);
  EXPECT_TRUE(std::filesystem::is_regular_file(out + "/path.png"));
  EXPECT_TRUE(std::filesystem::is_regular_file(out + "/metrics.json"));
  EXPECT_TRUE(std::filesystem::is_regular_file(out + "/effective.ini"));
  // One "stamp x y yaw" line per simulated step, ending at the goal.
  std::ifstream truth(out + "/ground_truth.txt");
  std::string line, last;
  int lines = 0;
  while (std::getline(truth, line))
    if (!line.empty() && line[0] != '#') ++lines, last = line;
  EXPECT_EQ(lines, r.cycles - 1);  // the last cycle reports arrival before stepping
  std::istringstream ss(last);
  double t, x, y;
  ss >> t >> x >> y;
  EXPECT_NEAR(std::hypot(x - scenario.goals().back().x, y - scenario.goals().back().y), r.final_goal_error_m, 1e-3);
}
