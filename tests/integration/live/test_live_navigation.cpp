// `slamnav live` with a prior map: navigation in closed loop on the simulated
// base (simulated lidar + odometry drivers through the exact live path, the
// navigator driving only through the BaseAdapter), a goal inside an obstacle
// failing typed, the required lidar going silent -> emergency stop -> a clean
// typed stop, localization of SENA (replayed through the replay sensor) on the
// map `slamnav map` made of it, and bad command-line input as typed errors.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "LiveCli.h"

namespace fs = std::filesystem;

namespace {
const std::string kSrc = SLAMNAV_SOURCE_DIR;
const std::string kSena =
    std::string(SLAMNAV_MRPT_DATASETS) + "/2006-01ENE-21-SENA_Telecom Faculty_one_loop_only.rawlog";
const std::string kOffice = kSrc + "/maps/worlds/office.yaml";

using slamnav::test::CliRun;
using slamnav::test::slurp;

CliRun run(const std::string& args) { return slamnav::test::runSlamnav(args, "live_nav_cli.log"); }

std::string dir(const std::string& name) { return slamnav::test::freshDir(name); }

std::string writeFile(const std::string& name, const std::string& text) {
  const std::string p = (fs::temp_directory_path() / name).string();
  std::ofstream(p) << text;
  return p;
}

/// The preset with `key = value` replaced in [section] (the key must be there).
std::string presetWith(const std::string& preset, const std::string& section, const std::string& key,
                       const std::string& value) {
  std::string text = slurp(kSrc + "/ini/" + preset);
  const auto at = text.find("[" + section + "]\n");
  EXPECT_NE(at, std::string::npos) << section;
  const std::regex line("\n" + key + " = [^\n]*");
  std::smatch m;
  std::string tail = text.substr(at);
  EXPECT_TRUE(std::regex_search(tail, m, line)) << key;
  return text.substr(0, at) + tail.substr(0, m.position(0)) + "\n" + key + " = " + value +
         tail.substr(m.position(0) + m.length(0));
}

/// A copy of the sim preset in TMPDIR, its relative paths made absolute.
std::string presetCopy(const std::string& name, std::string text) {
  for (const std::string rel : {"../maps/", "navigate.ini"}) {
    const auto at = text.find(" = " + rel);
    EXPECT_NE(at, std::string::npos) << rel;
    text.insert(at + 3, kSrc + "/ini/");
  }
  return writeFile(name, text);
}

/// The number after "key": in a JSON text (the first occurrence after `from`).
double number(const std::string& json, const std::string& key, std::size_t from = 0) {
  const auto at = json.find("\"" + key + "\": ", from);
  if (at == std::string::npos) return NAN;
  return std::strtod(json.c_str() + at + key.size() + 4, nullptr);
}
std::string text(const std::string& json, const std::string& key) {
  const std::regex r("\"" + key + "\": \"([^\"]*)\"");
  std::smatch m;
  return std::regex_search(json, m, r) ? m[1].str() : "";
}

struct Pose {
  double t, x, y, yaw;
};
std::vector<Pose> readTum(const std::string& path) {
  std::vector<Pose> v;
  std::ifstream in(path);
  for (std::string l; std::getline(in, l);) {
    if (l.empty() || l[0] == '#') continue;
    std::istringstream ss(l);
    Pose p;
    double z, qx, qy, qz, qw;
    ss >> p.t >> p.x >> p.y >> z >> qx >> qy >> qz >> qw;
    p.yaw = 2 * std::atan2(qz, qw);
    v.push_back(p);
  }
  return v;
}
}  // namespace

TEST(LiveNavigation, SimulatedCarReachesAGoalThroughTheLivePath) {
  const std::string out = dir("live_nav_goal");
  const CliRun r = run("live --config " + kSrc + "/ini/live-sim-nav.ini --map " + kOffice +
                       " --initial-pose 3,4,90 --goal 3.5,7.5,90 --out " + out + " --duration-s 40");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string nav = slurp(out + "/navigation.json");
  EXPECT_EQ(text(nav, "outcome"), "arrived") << nav;
  EXPECT_LT(number(nav, "true_final_error_m"), 0.3 + 0.15) << nav;  // tolerance + localization error
  EXPECT_EQ(number(nav, "collisions"), 0) << nav;
  EXPECT_GT(number(nav, "min_clearance_m"), 0.05) << nav;
  EXPECT_LT(number(nav, "localization_error_max_m"), 0.2) << nav;
  const double path = number(nav, "path_length_m"), best = number(nav, "optimal_length_m");
  EXPECT_GT(path, 0.8 * best) << nav;
  EXPECT_LT(path, 1.5 * best) << nav;
  for (const char* f : {"trajectory.tum", "localization.csv", "report.json", "effective.ini", "recording.rawlog"})
    EXPECT_TRUE(fs::exists(out + "/" + f)) << f;
  const std::string report = slurp(out + "/report.json");
  EXPECT_GT(number(report, "confidence_mean"), 0.5) << report;
  EXPECT_EQ(number(report, "lost"), 0) << report;
  EXPECT_NE(r.output.find("conf "), std::string::npos) << r.output;  // the status line
  EXPECT_NE(r.output.find("goal 1/1"), std::string::npos) << r.output;
  EXPECT_NE(slurp(out + "/effective.ini").find("[dwa]"), std::string::npos);  // the navigator's sections too
}

TEST(LiveNavigation, GoalInsideAnObstacleFailsTyped) {
  const std::string out = dir("live_nav_occupied");
  // The box in the middle room of the office world.
  const CliRun r = run("live --config " + kSrc + "/ini/live-sim-nav.ini --map " + kOffice +
                       " --initial-pose 3,4,90 --goal 15,14.75 --out " + out + " --duration-s 20");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  const std::string nav = slurp(out + "/navigation.json");
  EXPECT_EQ(text(nav, "outcome"), "failed") << nav;
  EXPECT_EQ(text(nav, "reason"), "goal occupied") << nav;
  EXPECT_NE(r.output.find("0 of 1 goal(s) reached"), std::string::npos) << r.output;
}

TEST(LiveNavigation, SilentLidarTriggersTheEmergencyStopAndACleanTypedStop) {
  const std::string ini =
      presetCopy("silent.ini", presetWith("live-sim-nav.ini", "device.LIDAR", "fault_silent_after_s", "3"));
  const std::string out = dir("live_nav_silent");
  const CliRun r = run("live --config " + ini + " --map " + kOffice + " --initial-pose 3,4,90 --goal 15,17 --out " +
                       out + " --duration-s 30");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  const std::string nav = slurp(out + "/navigation.json");
  EXPECT_EQ(text(nav, "outcome"), "failed") << nav;
  EXPECT_EQ(text(nav, "reason"), "emergency stop") << nav;
  EXPECT_NE(nav.find("lost LIDAR"), std::string::npos) << nav;
  EXPECT_LT(number(nav, "time_s"), 6.0) << nav;  // silent at 3 s, lost after 0.5 s
  const std::string report = slurp(out + "/report.json");
  EXPECT_GE(number(report, "emergency_stops"), 1) << report;
  EXPECT_EQ(number(report, "collisions"), 0) << report;
  for (const char* f : {"trajectory.tum", "localization.csv", "navigation.json", "recording.rawlog"})
    EXPECT_TRUE(fs::exists(out + "/" + f)) << f;
}

TEST(LiveNavigation, DurationEndsTheGoalTypedAndWritesEverything) {
  const std::string out = dir("live_nav_duration");
  const CliRun r = run("live --config " + kSrc + "/ini/live-sim-nav.ini --map " + kOffice +
                       " --initial-pose 3,4,90 --goal 27,5 --goal 15,17 --out " + out + " --duration-s 3");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  const std::string nav = slurp(out + "/navigation.json");
  EXPECT_EQ(text(nav, "reason"), "duration reached") << nav;
  EXPECT_NE(nav.find("\"not attempted\""), std::string::npos) << nav;  // the second goal
  EXPECT_LT(number(nav, "time_s"), 3.5) << nav;
  for (const char* f : {"trajectory.tum", "localization.csv", "report.json", "effective.ini", "recording.rawlog"})
    EXPECT_TRUE(fs::exists(out + "/" + f)) << f;
}

TEST(LiveLocalization, SenaReplayedTracksOnTheMapSlamnavMapMadeOfIt) {
  const std::string map = dir("loc_sena_map");
  const CliRun m = run("map --config " + kSrc + "/ini/slam-2d.ini --input \"" + kSena + "\" --out " + map);
  ASSERT_EQ(m.exit_code, 0) << m.output;
  const auto slam = readTum(map + "/trajectory.tum");
  ASSERT_GT(slam.size(), 200u);
  const std::string out = dir("loc_sena");
  char pose[96];
  std::snprintf(pose, sizeof pose, "%.4f,%.4f,%.4f", slam[0].x, slam[0].y, slam[0].yaw * 180 / M_PI);
  const CliRun r = run("live --config " + kSrc + "/ini/live-replay.ini --map " + map + " --initial-pose " + pose +
                       " --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string report = slurp(out + "/report.json");
  EXPECT_EQ(number(report, "scans"), slam.size()) << report;
  EXPECT_GT(number(report, "confidence_mean"), 0.8) << report;  // measured 0.92
  EXPECT_EQ(number(report, "lost"), 0) << report;
  const auto loc = readTum(out + "/trajectory.tum");
  ASSERT_EQ(loc.size(), slam.size());
  double worst = 0, sum = 0;
  for (std::size_t i = 0; i < loc.size(); ++i) {
    ASSERT_NEAR(loc[i].t, slam[i].t, 1e-6);
    const double d = std::hypot(loc[i].x - slam[i].x, loc[i].y - slam[i].y);
    worst = std::max(worst, d);
    sum += d;
  }
  // Measured: mean 0.032 m, max 0.34 m (scan 128, in the degraded stretch) against the SLAM trajectory.
  EXPECT_LT(sum / loc.size(), 0.1);
  EXPECT_LT(worst, 0.5);
  const std::string csv = slurp(out + "/localization.csv");
  EXPECT_EQ(csv.rfind("stamp,x,y,yaw,confidence", 0), 0u);
}

TEST(LiveNavigation, BadGoalsLineAndBadMapAreTypedErrors) {
  const std::string goals = writeFile("goals.txt", "# two goals\n3 8\n4 x 90\n");
  const CliRun bad = run("live --config " + kSrc + "/ini/live-sim-nav.ini --dry-run --map " + kOffice +
                         " --goals " + goals);
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_NE(bad.output.find(goals + ":3: expected 'x y [yaw_deg]'"), std::string::npos) << bad.output;
  const CliRun goal = run("live --config " + kSrc + "/ini/live-sim-nav.ini --dry-run --map " + kOffice + " --goal 3");
  EXPECT_NE(goal.exit_code, 0);
  EXPECT_NE(goal.output.find("--goal expects x,y"), std::string::npos) << goal.output;
  const CliRun nomap = run("live --config " + kSrc + "/ini/live-sim-nav.ini --dry-run --goal 3,4");
  EXPECT_NE(nomap.exit_code, 0);
  EXPECT_NE(nomap.output.find("need --map"), std::string::npos) << nomap.output;
  const std::string out = dir("live_bad_map");
  const CliRun map = run("live --config " + kSrc + "/ini/live-sim-nav.ini --map /nonexistent/office.yaml --out " + out);
  EXPECT_NE(map.exit_code, 0);
  EXPECT_NE(map.output.find("/nonexistent/office.yaml: map not found"), std::string::npos) << map.output;
  const std::string junk = writeFile("junk.gridmap", "not a map");
  const CliRun unreadable = run("live --config " + kSrc + "/ini/live-sim-nav.ini --map " + junk + " --out " + out);
  EXPECT_NE(unreadable.exit_code, 0);
  EXPECT_NE(unreadable.output.find(junk), std::string::npos) << unreadable.output;
}
