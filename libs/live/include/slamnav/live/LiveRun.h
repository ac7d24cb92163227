// One live run: devices in threads -> LiveSource -> io::MeasurementStream (the
// replay path: checks, overrides, time order) -> slam::MapSession (or, with a
// prior map, LiveLocalization; with goals, LiveNavigation on top), with the
// recording written as data arrives, a status line, device faults reported,
// the robot base's watchdog and emergency stop, and Ctrl-C / duration ending
// the run cleanly. Writes the MapSession outputs plus a "live" block in report.json.
//
//   1. open the recording and the devices, start their threads;
//   2. until the devices ended, the duration passed or a stop was requested:
//      poll the stream, feed the session, check sensor loss (e-stop), tick the
//      base, print new device events and the status line;
//   3. drain, finish the session, write the report.
#pragma once

#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "slamnav/common/Json.h"
#include "slamnav/live/Goals.h"
#include "slamnav/live/LiveConfig.h"

namespace slamnav::live {

struct LiveRunOptions {
  double duration_s = -1;          ///< overrides [live] duration_s when >= 0
  std::ostream* status = nullptr;  ///< status line and device events (nullptr: quiet)
  std::string map_path;            ///< localize on this prior map instead of mapping (Goals.h: loadPriorMap)
  std::optional<common::Pose2> initial_pose;  ///< on the prior map; none: global relocalization
  std::vector<LiveGoal> goals;     ///< navigate to these (needs map_path and a robot base)
};

struct LiveRunResult {
  common::Json report;
  std::string summary;
  std::string stop_reason;
  bool complete = true;     ///< ended by the devices or the duration (not by an error)
  bool interrupted = false;  ///< Ctrl-C
  std::size_t goals = 0, goals_arrived = 0;
};

/// `out_dir` must exist. Throws common::ConfigError (devices, missing navigation settings),
/// common::InputError (unreadable map), common::UsageError (goals without a map) and common::Error (recording).
LiveRunResult runLive(const LiveConfig& cfg, const std::string& out_dir, const LiveRunOptions& options);

}  // namespace slamnav::live
