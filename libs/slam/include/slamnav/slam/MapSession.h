// One mapping run fed a time-ordered measurement stream one measurement at a
// time: the single path shared by log replay (`slamnav map`) and live sensors
// (`slamnav live`). The INI's [pipeline] type picks the implementation.
//
//   auto session = slam::makeMapSession(cfg, out_dir);
//   while (auto m = stream.next()) session->add(*m);
//   session->finish({input, format, "end of input", true, seconds});
#pragma once

#include <cstddef>
#include <memory>
#include <string>

#include "slamnav/common/Json.h"
#include "slamnav/io/Measurement.h"
#include "slamnav/slam/MapConfig.h"

namespace slamnav::slam {

/// How the run ended, for report.json.
struct RunInfo {
  std::string input;   ///< file (or "live")
  std::string format;  ///< rawlog, carmen, live, ...
  std::string stop_reason = "end of input";
  bool complete = true;
  double seconds = 0;  ///< wall time of the whole run, reading included
};

class MapSession {
 public:
  virtual ~MapSession() = default;
  /// Measurements must come in time order (MeasurementStream guarantees it);
  /// kinds the pipeline does not use are ignored.
  virtual void add(const io::Measurement& m) = 0;
  /// Sensor frames (scans / sweeps) used so far.
  virtual std::size_t frames() const = 0;
  /// Final solve, then every output file and report.json into the output
  /// folder, each atomically. Returns the report.
  virtual common::Json finish(const RunInfo& info) = 0;
  /// One line for the terminal after finish().
  virtual std::string summary() const = 0;
};

/// The fields every report.json opens with: pipeline, input, format, complete,
/// stop_reason (a session adds its own after them).
common::Json reportHeader(const std::string& pipeline, const RunInfo& info);

/// The session for cfg.pipeline.type writing into out_dir (which must exist).
/// Defined in libs/slam3d (MapFactory.cpp), which sees both pipelines.
std::unique_ptr<MapSession> makeMapSession(const MapConfig& cfg, const std::string& out_dir);

/// The 2D lidar pipeline's session (what makeMapSession returns for lidar2d).
std::unique_ptr<MapSession> makeLidar2DSession(const MapConfig& cfg, const std::string& out_dir);

}  // namespace slamnav::slam
