// A* (ours) against mrpt::nav::PlannerSimple2D on the same maps, in one run.
#pragma once

#include <string>
#include <vector>

#include "slamnav/planning/OccupancyGrid.h"

namespace slamnav::bench {

struct NamedMap {
  std::string name;
  planning::OccupancyGrid grid;
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> queries;  ///< start, goal (map frame)
};

/// Runs every query on every map with both planners; returns a Markdown table.
std::string runPlannerBench(const std::vector<NamedMap>& maps, double robot_radius_m);

}  // namespace slamnav::bench
