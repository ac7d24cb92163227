// What `slamnav live` is told on the command line besides the INI: the prior
// map to localize on, the initial pose and the navigation goals. Pure parsing,
// typed errors: common::UsageError for a bad option value, common::InputError
// naming FILE:LINE for a bad line of a goals file or FILE for a bad map.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "slamnav/common/Pose2.h"

namespace slamnav::sim {
class WorldMap;
}

namespace slamnav::live {

/// A navigation goal in the map frame (yaw: final heading when given).
struct LiveGoal {
  double x = 0, y = 0;
  std::optional<double> yaw_rad;
  std::string origin;  ///< "--goal 3,4" or "goals.txt:2" (for reports)
};

/// "x,y,yaw_deg" (--initial-pose); UsageError naming `option` when malformed.
common::Pose2 parsePose(const std::string& text, const std::string& option);
/// "x,y" or "x,y,yaw_deg" (--goal).
LiveGoal parseGoal(const std::string& text);
/// One "x y [yaw_deg]" per line ('#' comments and blank lines skipped); a bad
/// line is an InputError naming FILE:LINE; an empty or unreadable file too.
std::vector<LiveGoal> loadGoalsFile(const std::string& path);

/// The prior map: a ROS map_server YAML (+ image), a .gridmap(.gz), or a
/// `slamnav map` output folder (its map.gridmap.gz). InputError naming the path.
std::shared_ptr<const sim::WorldMap> loadPriorMap(const std::string& path);

}  // namespace slamnav::live
