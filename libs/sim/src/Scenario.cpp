#include "slamnav/sim/Scenario.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "slamnav/config/Loader.h"

namespace slamnav::sim {

void ScenarioParams::validate() const {
  if (map.empty()) throw config::InvalidParam("map", "is required");
  if (start.size() != 3) throw config::InvalidParam("start", "needs x_m y_m yaw_deg");
  if (goals.size() < 2 || goals.size() % 2 != 0) throw config::InvalidParam("goals", "needs x y pairs (at least one goal)");
  if (!goal_yaws_deg.empty() && goal_yaws_deg.size() * 2 != goals.size())
    throw config::InvalidParam("goal_yaws_deg", "needs one heading per goal (or none)");
  if (expect == "fail" && expect_reason.empty()) throw config::InvalidParam("expect_reason", "a 'fail' scenario must say why");
  if (dt_s > time_limit_s) throw config::InvalidParam("dt_s", "is longer than time_limit_s");
}

void KidnapParams::validate() const {
  if (at_s > 0 && to.size() != 3) throw config::InvalidParam("to", "needs x_m y_m yaw_deg");
}

void UnmappedParams::validate() const {
  if (boxes.size() % 4 != 0) throw config::InvalidParam("boxes", "needs x0 y0 x1 y1 per box");
  for (size_t i = 0; i < boxes.size(); i += 4)
    if (boxes[i + 2] <= boxes[i] || boxes[i + 3] <= boxes[i + 1])
      throw config::InvalidParam("boxes", "box " + std::to_string(i / 4) + " needs x0 < x1 and y0 < y1");
}

common::Pose2 KidnapParams::T_world_to() const { return {to[0], to[1], to[2] * M_PI / 180.0}; }

common::Pose2 Scenario::T_world_start() const {
  return {scenario.start[0], scenario.start[1], scenario.start[2] * M_PI / 180.0};
}

std::vector<NavGoal> Scenario::goals() const {
  std::vector<NavGoal> out;
  for (size_t i = 0; i + 1 < scenario.goals.size(); i += 2) {
    NavGoal g;
    g.x = scenario.goals[i];
    g.y = scenario.goals[i + 1];
    g.tolerance_m = scenario.goal_tolerance_m;
    if (!scenario.goal_yaws_deg.empty()) g.yaw_rad = scenario.goal_yaws_deg[i / 2] * M_PI / 180.0;
    g.yaw_tolerance_rad = scenario.goal_yaw_tolerance_deg * M_PI / 180.0;
    out.push_back(g);
  }
  return out;
}

std::vector<MovingObstacle> Scenario::movingObstacles() const {
  std::vector<MovingObstacle> out;
  for (const auto& [name, p] : obstacles) out.emplace_back(name, p);
  return out;
}

namespace {

std::string resolveMap(const std::string& file, const std::string& map, const std::string& mrpt_dir) {
  namespace fs = std::filesystem;
  const std::string kMrpt = "mrpt:";
  const fs::path p = map.rfind(kMrpt, 0) == 0 ? fs::path(mrpt_dir) / map.substr(kMrpt.size())
                     : fs::path(map).is_absolute() ? fs::path(map)
                                                   : fs::path(file).parent_path() / map;
  if (!fs::is_regular_file(p)) throw common::ConfigError(file, "scenario", "map", "file not found: " + p.string());
  return fs::weakly_canonical(p).string();
}

}  // namespace

std::vector<std::string> scenarioFiles2D(const std::string& dir) {
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (e.path().extension() == ".ini" && name.rfind("3d-", 0) != 0) files.push_back(e.path().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

Scenario loadScenario(const std::string& path, const std::string& mrpt_datasets_dir) {
  config::Loader loader(config::IniFile::load(path));
  Scenario s;
  s.file = path;
  s.name = std::filesystem::path(path).stem().string();
  s.scenario = loader.load<ScenarioParams>("scenario");
  s.robot = loader.load<RobotParams>("robot");
  s.lidar = loader.load<LidarParams>("lidar");
  s.odometry = loader.load<OdometryNoiseParams>("odometry");
  s.localization = loader.load<LocalizationNoiseParams>("localization");
  s.kidnap = loader.load<KidnapParams>("kidnap");
  s.unmapped = loader.load<UnmappedParams>("unmapped");
  for (const auto& section : loader.sectionsWithPrefix("obstacle."))
    s.obstacles.emplace_back(section.substr(9), loader.load<MovingObstacleParams>(section));
  loader.finish();
  s.map_path = resolveMap(path, s.scenario.map, mrpt_datasets_dir);
  s.effective = loader.effective();
  return s;
}

}  // namespace slamnav::sim
