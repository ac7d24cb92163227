// Metrics of one scenario run by one navigator.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "slamnav/sim/SimRobotInterface.h"

namespace slamnav::sim {

struct RunResult {
  std::string scenario, navigator;
  std::string outcome;         ///< "arrived", "failed" (navigator gave up) or "timeout"
  std::string reason;          ///< the navigator's reason, or ours
  bool expected = false;       ///< outcome matches the scenario's expectation
  double time_s = 0;           ///< simulated time until the outcome
  double path_length_m = 0;    ///< ground-truth distance driven
  std::optional<double> optimal_length_m;  ///< grid Dijkstra on the inflated map (none: no path)
  double min_clearance_m = 0;  ///< footprint to anything (capped at Simulator::kClearanceSearchM)
  int collisions = 0;          ///< separate contact episodes
  double time_in_collision_s = 0;
  double final_goal_error_m = 0;  ///< ground truth to the last goal
  double max_pose_error_m = 0;    ///< reported pose vs ground truth
  double cpu_ms_mean = 0, cpu_ms_max = 0;  ///< navigator CPU per control cycle
  int cycles = 0;
  std::vector<NavEvent> events;

  bool arrived() const { return outcome == "arrived"; }
  /// path_length_m / optimal_length_m, when both exist.
  std::optional<double> pathRatio() const;
};

}  // namespace slamnav::sim
