// slamnav map: build a map and a trajectory from a log (rawlog or CARMEN).
#include <malloc.h>

#include <chrono>
#include <iostream>

#include "Command.h"
#include "slamnav/common/AtomicFile.h"
#include "slamnav/common/Progress.h"
#include "slamnav/common/StopRequest.h"
#include "slamnav/config/Loader.h"
#include "slamnav/io/MeasurementStream.h"
#include "slamnav/slam/MapConfig.h"
#include "slamnav/slam/MapSession.h"

namespace slamnav::app {
namespace {

// Feed the stream to the session until the end, an input error or Ctrl-C;
// whatever was read before a bad record is kept.
slam::RunInfo feed(io::MeasurementStream& stream, slam::MapSession& session) {
  slam::RunInfo info;
  common::Progress progress("map", 1.0, "frames", &std::cerr);
  try {
    while (auto m = stream.next()) {
      if (common::stopRequested()) {
        info.stop_reason = "interrupted";
        info.complete = false;
        break;
      }
      session.add(*m);
      progress.update(stream.fractionRead(), session.frames());
    }
  } catch (const common::InputError& e) {
    info.stop_reason = e.what();
    info.complete = false;
    std::cerr << "\nslamnav map: warning: " << e.what() << " (mapping what was read before it)\n";
  }
  return info;
}

int runMap(const Args& raw) {
  // Blocks up to 8 MiB (likelihood grids, index grids, local maps: built and
  // dropped all the time) come from the heap instead of fresh mmap pages: half
  // the page faults, ~6 % less CPU on a short log, ~14 MiB more peak RSS.
  mallopt(M_MMAP_THRESHOLD, 8 << 20);
  // ... and freed heap memory is kept instead of returned at every free of a
  // large block (glibc trims above 128 KiB): the next grid reuses mapped pages
  // (carmen/aces: page faults 51k -> 27k, ~7 % less CPU; peak RSS +~18 MiB).
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
  const Args args = raw.parse({"config", "input", "out"}, {});
  const std::string input = args.required("input"), out = args.required("out");
  const auto cfg_path = args.option("config");
  config::Loader loader(cfg_path ? config::IniFile::load(*cfg_path) : config::IniFile());
  const slam::MapConfig cfg = slam::loadMapConfig(loader);
  common::ensureDirectory(out);
  loader.effective().save(out + "/effective.ini");

  const auto t0 = std::chrono::steady_clock::now();
  common::installStopHandler();
  io::MeasurementStream stream(input, cfg.ingest);
  const auto session = slam::makeMapSession(cfg, out);
  slam::RunInfo info = feed(stream, *session);
  info.input = stream.report().file;
  info.format = stream.report().format;
  info.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  session->finish(info);
  std::cout << "map: " << session->summary() << " -> " << out << "\n";
  return info.complete ? 0 : (common::stopRequested() ? 130 : 1);
}

}  // namespace

SLAMNAV_COMMAND("map", "build a map and trajectory from a log (2D lidar SLAM; 3D lidar-inertial when the INI says so)",
                "map --config ini/slam-2d.ini --input FILE(.rawlog|.clf|.log)[.gz] --out DIR", runMap);

}  // namespace slamnav::app
