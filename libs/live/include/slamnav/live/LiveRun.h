// One live run: devices in threads -> LiveSource -> io::MeasurementStream (the
// replay path: checks, overrides, time order) -> slam::MapSession, with the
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

#include <ostream>
#include <string>

#include "slamnav/common/Json.h"
#include "slamnav/live/LiveConfig.h"

namespace slamnav::live {

struct LiveRunOptions {
  double duration_s = -1;          ///< overrides [live] duration_s when >= 0
  std::ostream* status = nullptr;  ///< status line and device events (nullptr: quiet)
};

struct LiveRunResult {
  common::Json report;
  std::string summary;
  std::string stop_reason;
  bool complete = true;     ///< ended by the devices or the duration (not by an error)
  bool interrupted = false;  ///< Ctrl-C
};

/// `out_dir` must exist. Throws common::ConfigError (devices) and common::Error (recording).
LiveRunResult runLive(const LiveConfig& cfg, const std::string& out_dir, const LiveRunOptions& options);

}  // namespace slamnav::live
