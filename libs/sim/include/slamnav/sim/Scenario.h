// A navigation scenario (scenarios/*.ini): map, robot, start, goals, moving
// obstacles, sensor noise, pose source, time limit and expected outcome, read
// strictly (an unknown key or section is an error naming file and key).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "slamnav/config/EffectiveConfig.h"
#include "slamnav/config/Field.h"
#include "slamnav/sim/MovingObstacle.h"
#include "slamnav/sim/NavigatorUnderTest.h"
#include "slamnav/sim/SimRobotInterface.h"
#include "slamnav/sim/Simulator.h"

namespace slamnav::sim {

/// The [scenario] section.
struct ScenarioParams {
  std::string description;
  std::string map;                  ///< relative to the scenario file, or "mrpt:<file>" in MRPT's datasets
  std::vector<double> start = {0, 0, 0};  ///< x_m y_m yaw_deg
  std::vector<double> goals;        ///< x0 y0 x1 y1 ... (m), visited in order
  double goal_tolerance_m = 0.3;
  std::vector<double> goal_yaws_deg;  ///< empty, or one heading per goal
  double goal_yaw_tolerance_deg = 10;
  double time_limit_s = 120;
  double dt_s = 0.1;
  std::string pose_source = "ground_truth";
  std::string expect = "arrive";
  std::string expect_reason;        ///< why a "fail" scenario must fail
  std::string note;                 ///< caveats (e.g. a placeholder map)

  template <class V>
  void visit(V& v) {
    v.field("description", description, "what the scenario tests");
    v.field("map", map, "map file (.yaml ROS map_server, .gridmap[.gz]); relative to this file or mrpt:<name>");
    v.field("start", start, "start pose: x_m y_m yaw_deg");
    v.field("goals", goals, "goal positions x0 y0 x1 y1 ... (m), in order");
    v.field("goal_tolerance_m", goal_tolerance_m, "a goal is reached within this distance", config::positive());
    v.field("goal_yaws_deg", goal_yaws_deg, "heading at each goal (deg), empty = any");
    v.field("goal_yaw_tolerance_deg", goal_yaw_tolerance_deg, "a goal heading is reached within this",
            config::between(0.1, 180));
    v.field("time_limit_s", time_limit_s, "simulated time budget", config::positive());
    v.field("dt_s", dt_s, "control and simulation period", config::between(0.001, 1.0));
    v.field("pose_source", pose_source, "pose given to the navigator",
            config::Choices{{"ground_truth", "odometry", "localization"}});
    v.field("expect", expect, "expected outcome", config::Choices{{"arrive", "fail"}});
    v.field("expect_reason", expect_reason, "why a 'fail' scenario must fail");
    v.field("note", note, "caveats");
  }
  void validate() const;
};

/// The [kidnap] section: the robot is carried elsewhere mid-run (the odometry does not see it).
struct KidnapParams {
  double at_s = 0;              ///< 0 = no kidnapping
  std::vector<double> to;       ///< x_m y_m yaw_deg

  template <class V>
  void visit(V& v) {
    v.field("at_s", at_s, "simulated time of the kidnapping, 0 = none", config::nonNegative());
    v.field("to", to, "where the robot is carried: x_m y_m yaw_deg");
  }
  void validate() const;
  bool enabled() const { return at_s > 0; }
  common::Pose2 T_world_to() const;
};

/// The [unmapped] section: the simulated world differs from the prior map the
/// navigator and the localizer are given (unmapped static clutter: boxes,
/// furniture). The simulator ray-casts and collides with the boxes; the
/// planner and the localizer never see them in their map.
struct UnmappedParams {
  std::vector<double> boxes;  ///< x0 y0 x1 y1 per box (m, world frame), axis-aligned
  std::string note;           ///< what the clutter stands for

  template <class V>
  void visit(V& v) {
    v.field("boxes", boxes, "unmapped boxes in the simulated world only: x0 y0 x1 y1 per box (m)");
    v.field("note", note, "what the clutter stands for");
  }
  void validate() const;
  int count() const { return static_cast<int>(boxes.size() / 4); }
};

struct Scenario {
  std::string file;
  std::string name;      ///< file name without .ini
  std::string map_path;  ///< resolved
  ScenarioParams scenario;
  RobotParams robot;
  LidarParams lidar;
  OdometryNoiseParams odometry;
  LocalizationNoiseParams localization;
  KidnapParams kidnap;
  UnmappedParams unmapped;
  std::vector<std::pair<std::string, MovingObstacleParams>> obstacles;
  config::EffectiveConfig effective;

  common::Pose2 T_world_start() const;
  std::vector<NavGoal> goals() const;
  std::vector<MovingObstacle> movingObstacles() const;
};

/// The 2D scenarios of a folder (*.ini except the 3D simulator's 3d-*.ini), sorted.
std::vector<std::string> scenarioFiles2D(const std::string& dir);

/// Read a scenario file strictly; throws common::ConfigError naming file, [section] and key.
Scenario loadScenario(const std::string& path, const std::string& mrpt_datasets_dir = "/usr/share/mrpt/datasets");

}  // namespace slamnav::sim
