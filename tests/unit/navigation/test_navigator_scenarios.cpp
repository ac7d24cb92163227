// The navigator through the scenario runner (MRPT robot interface over our
// simulator) on shipped scenarios, with the shipped configuration.
#include <gtest/gtest.h>

#include <functional>

#include "slamnav/config/Loader.h"
#include "slamnav/navigation/SimLocalizer.h"
#include "slamnav/navigation/SlamnavNavigator.h"
#include "slamnav/sim/ScenarioRunner.h"

using namespace slamnav;

namespace {
sim::RunResult run(const std::string& name) {
  config::Loader l(config::IniFile::load(std::string(SLAMNAV_SOURCE_DIR) + "/ini/navigate.ini"));
  const auto cfg = navigation::loadNavigatorConfig(l);
  const auto s = sim::loadScenario(std::string(SLAMNAV_SOURCE_DIR) + "/scenarios/" + name + ".ini");
  sim::RunOptions o;
  o.write_rawlog = o.write_image = false;
  return sim::runScenario(s, navigation::slamnavFactory(cfg), navigation::withLocalizer(o, cfg.localizer, s));
}
}  // namespace

TEST(NavigatorScenarios, OpenSpaceArrivesWithoutCollision) {
  const auto r = run("open_space");
  EXPECT_EQ(r.outcome, "arrived") << r.reason;
  EXPECT_EQ(r.collisions, 0);
  EXPECT_LE(r.final_goal_error_m, 0.3);
  ASSERT_TRUE(r.pathRatio());
  EXPECT_LT(*r.pathRatio(), 1.3);
}

// Time to goal: in the open a 1 m/s robot drives at its top speed (measured
// 15.5 s for 13.7 m incl. the start turn and the goal approach; MRPT's navigator
// 14.4-14.6 s; before the critics' horizon fix 21.1 s, a 0.65 m/s average).
TEST(NavigatorScenarios, OpenSpaceIsDrivenNearTopSpeed) {
  const auto r = run("open_space");
  ASSERT_EQ(r.outcome, "arrived") << r.reason;
  const double v_max = 1.0;  // scenarios/open_space.ini [robot] max_v_mps
  EXPECT_GE(r.path_length_m / r.time_s, 0.85 * v_max) << r.time_s << " s for " << r.path_length_m << " m";
  EXPECT_LT(r.time_s, 16.5);
}

TEST(NavigatorScenarios, OfficeCorridorsArrivesWithoutCollision) {
  const auto r = run("office_corridors");
  EXPECT_EQ(r.outcome, "arrived") << r.reason;
  EXPECT_EQ(r.collisions, 0);
  EXPECT_TRUE(r.expected);
}

TEST(NavigatorScenarios, PolygonRobotThroughOfficeDoorsArrives) {
  const auto r = run("polygon_footprint");  // needs the narrow (inscribed-radius) costmap
  EXPECT_EQ(r.outcome, "arrived") << r.reason;
  EXPECT_EQ(r.collisions, 0);
}

TEST(NavigatorScenarios, BlockedRouteIsReplannedAndArrives) {
  const auto r = run("blocked_replan");
  EXPECT_EQ(r.outcome, "arrived") << r.reason;
  EXPECT_EQ(r.collisions, 0);
}

TEST(NavigatorScenarios, UnreachableGoalFailsWithNoPath) {
  const auto r = run("unreachable_goal");
  EXPECT_EQ(r.outcome, "failed");
  EXPECT_EQ(r.reason.rfind("no path", 0), 0u) << r.reason;
  EXPECT_TRUE(r.expected);
  EXPECT_LT(r.time_s, 1.0);  // gives up at once, not at the time limit
}

// pose_source = localization on the slamnav-made Intel map: our localizer, not
// ground truth, gives the pose; the robot is kidnapped 12 s in, the localizer
// notices within a second, relocalizes globally and the navigator replans.
TEST(NavigatorScenarios, KidnappedRobotRelocalizesAndArrives) {
  const auto r = run("intel_kidnapped");
  EXPECT_EQ(r.outcome, "arrived") << r.reason;
  EXPECT_EQ(r.collisions, 0);
  ASSERT_TRUE(r.localization.used);
  EXPECT_EQ(r.localization.lost_events, 1);
  EXPECT_EQ(r.localization.relocalizations, 1);
  double kidnapped_s = -1, lost_s = -1;
  for (const auto& e : r.events) {
    if (e.what == "kidnapped") kidnapped_s = e.t_s;
    if (e.what == "localization lost") lost_s = e.t_s;
  }
  ASSERT_GT(kidnapped_s, 0);
  EXPECT_GT(lost_s, kidnapped_s);
  EXPECT_LT(lost_s - kidnapped_s, 1.0);
  EXPECT_LT(r.localization.error_mean_m, 0.2);  // the kidnapped second included
  EXPECT_LE(r.final_goal_error_m, 0.3 + 0.05);
}

namespace {
sim::RunResult runWith(const std::string& name, const std::function<void(navigation::NavigatorConfig&)>& edit) {
  config::Loader l(config::IniFile::load(std::string(SLAMNAV_SOURCE_DIR) + "/ini/navigate.ini"));
  auto cfg = navigation::loadNavigatorConfig(l);
  edit(cfg);
  const auto s = sim::loadScenario(std::string(SLAMNAV_SOURCE_DIR) + "/scenarios/" + name + ".ini");
  sim::RunOptions o;
  o.write_rawlog = o.write_image = false;
  return sim::runScenario(s, navigation::slamnavFactory(cfg), navigation::withLocalizer(o, cfg.localizer, s));
}
}  // namespace

// Kidnapped into a spot whose scan is ambiguous: the relocalizer fails while
// the robot stands; spinning in place gives it views until one is unambiguous.
// Without the spin the same view stays ambiguous and the navigator fails typed.
TEST(NavigatorScenarios, LostRobotSpinsUntilRelocalizedAndArrives) {
  const auto r = run("intel_kidnapped_ambiguous");
  EXPECT_EQ(r.outcome, "arrived") << r.reason;
  EXPECT_EQ(r.collisions, 0);
  EXPECT_EQ(r.localization.lost_events, 1);
  EXPECT_GE(r.localization.relocalization_failures, 1);  // ambiguous before the spin showed more
  EXPECT_EQ(r.localization.relocalizations, 1);
  EXPECT_GT(r.localization.time_lost_s, 1.0);
  ASSERT_TRUE(r.pathRatio());
  EXPECT_LT(*r.pathRatio(), 1.1);  // against the optimum from the landing pose
  const auto still = runWith("intel_kidnapped_ambiguous", [](auto& c) { c.navigator.lost_rotate_w_radps = 0; });
  EXPECT_EQ(still.outcome, "failed");
  EXPECT_EQ(still.reason.rfind("localization lost", 0), 0u) << still.reason;
  EXPECT_EQ(still.localization.relocalizations, 0);
}

// The simulated world holds 10 boxes and 2 people the prior map does not:
// regression bounds on the localization error and the run.
TEST(NavigatorScenarios, LocalizationWithUnmappedClutterStaysWithinBounds) {
  const auto r = run("intel_localization_clutter");
  EXPECT_EQ(r.outcome, "arrived") << r.reason;
  EXPECT_EQ(r.collisions, 0);
  ASSERT_TRUE(r.localization.used);
  EXPECT_EQ(r.localization.lost_events, 0);
  EXPECT_LT(r.localization.error_mean_m, 0.03);  // measured 0.009
  EXPECT_LT(r.localization.error_max_m, 0.15);   // measured 0.041
  EXPECT_LT(r.localization.yaw_error_max_deg, 2.0);
  EXPECT_GT(r.localization.confidence_mean, 0.6);
}
