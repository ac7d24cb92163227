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
  /// Optimal length given the events of the run (a door closing, a kidnapping):
  /// distance driven until the last event + the optimal length from where the
  /// robot was just after it (a kidnapping: the landing pose) through the goals
  /// not reached yet, on the world as it is after the event; without events the
  /// optimal length from the start on the world at t = 0 (none: no path).
  std::optional<double> optimal_length_m;
  /// The old reference: from the start with every door drawn closed, events ignored.
  std::optional<double> static_optimal_length_m;
  std::string optimal_basis;   ///< how optimal_length_m was made (the event it starts after)
  double min_clearance_m = 0;  ///< footprint to anything (capped at Simulator::kClearanceSearchM)
  int collisions = 0;          ///< separate contact episodes
  double time_in_collision_s = 0;
  double final_goal_error_m = 0;  ///< ground truth to the last goal
  double max_pose_error_m = 0;    ///< reported pose vs ground truth
  double cpu_ms_mean = 0, cpu_ms_max = 0;  ///< navigator CPU per control cycle
  double final_yaw_error_deg = 0;          ///< ground-truth heading to the last goal's (0 without one)
  /// pose_source = localization: the localizer's report against ground truth.
  struct Localization {
    bool used = false;
    double error_mean_m = 0, error_max_m = 0;  ///< position error of the valid reports
    double yaw_error_max_deg = 0;
    double confidence_mean = 0, confidence_min = 1;
    int lost_events = 0, relocalizations = 0, relocalization_failures = 0;
    double time_lost_s = 0;
    double cpu_ms_mean = 0, cpu_ms_max = 0;   ///< localizer CPU per cycle
  } localization;
  int cycles = 0;
  std::vector<NavEvent> events;

  bool arrived() const { return outcome == "arrived"; }
  /// path_length_m / optimal_length_m, when both exist.
  std::optional<double> pathRatio() const;
};

}  // namespace slamnav::sim
