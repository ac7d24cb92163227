// slamnav map: build a map and a trajectory from a log (rawlog or CARMEN).
#include <mrpt/obs/CObservation2DRangeScan.h>

#include <chrono>
#include <iostream>

#include "Command.h"
#include "slamnav/common/AtomicFile.h"
#include "slamnav/common/Json.h"
#include "slamnav/common/PeakMemory.h"
#include "slamnav/common/Progress.h"
#include "slamnav/common/StopRequest.h"
#include "slamnav/config/Loader.h"
#include "slamnav/io/MeasurementStream.h"
#include "slamnav/odometry/ScanConversion.h"
#include "slamnav/slam/MapConfig.h"
#include "slamnav/slam/Slam2D.h"
#include "slamnav/slam/Slam2DOutputs.h"
#include "slamnav/slam/WheelOdometryTracker.h"

namespace slamnav::app {
namespace {

using ScanPtr = std::shared_ptr<mrpt::obs::CObservation2DRangeScan>;

struct RunState {
  std::vector<ScanPtr> keyframe_scans;
  std::string stop_reason = "end of input";
  bool complete = true;
};

// Feed the stream to the pipeline until the end, an input error or Ctrl-C;
// whatever was read before a bad record is kept.
RunState feed(io::MeasurementStream& stream, slam::Slam2D& slam, std::string scan_label) {
  RunState st;
  slam::WheelOdometryTracker wheel;
  common::Progress progress("map", 1.0, "scans", &std::cerr);
  try {
    while (auto m = stream.next()) {
      if (common::stopRequested()) {
        st.stop_reason = "interrupted";
        st.complete = false;
        break;
      }
      if (m->kind == io::SensorKind::WheelOdometry && m->odometry) wheel.addOdometry(m->stamp_s, *m->odometry);
      if (m->kind != io::SensorKind::Scan2D) continue;
      if (scan_label.empty()) scan_label = m->label;
      if (m->label != scan_label) continue;
      auto scan = std::dynamic_pointer_cast<mrpt::obs::CObservation2DRangeScan>(m->obs);
      if (!scan) continue;
      odometry::PolarScan polar = odometry::toPolarScan(*scan);
      polar.stamp_s = m->stamp_s;
      if (slam.addScan(polar, wheel.atScan(m->stamp_s, m->odometry)).keyframe) st.keyframe_scans.push_back(scan);
      progress.update(stream.fractionRead(), slam.stats().scans);
    }
  } catch (const common::InputError& e) {
    st.stop_reason = e.what();
    st.complete = false;
    std::cerr << "\nslamnav map: warning: " << e.what() << " (mapping what was read before it)\n";
  }
  return st;
}

common::Json report(const slam::Slam2D& slam, const RunState& st, const io::StreamReport& in, double seconds) {
  const auto& s = slam.stats();
  common::Json j = common::Json::object();
  j["input"] = in.file;
  j["format"] = in.format;
  j["complete"] = st.complete;
  j["stop_reason"] = st.stop_reason;
  j["scans"] = s.scans;
  j["keyframes"] = s.keyframes;
  j["registration_failures"] = s.registration_failures;
  j["loop_candidates"] = s.loop_candidates;
  j["loops_accepted"] = s.loops_accepted;
  j["loops_rejected"] = s.loops_rejected;
  j["optimizations"] = s.optimizations;
  j["scans_refined"] = s.scans_refined;
  j["final_chi2"] = s.final_chi2;
  j["final_termination"] = s.final_termination;
  j["seconds"] = seconds;
  j["scans_per_second"] = seconds > 0 ? static_cast<double>(s.scans) / seconds : 0.0;
  j["peak_rss_mib"] = common::peakRssMiB();
  return j;
}

int runMap(const Args& raw) {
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
  slam::Slam2D slam(cfg.slam2d);
  const RunState st = feed(stream, slam, cfg.pipeline.scan_label);
  slam.finish();
  const auto files = slam::writeSlam2DOutputs(out, slam, st.keyframe_scans, cfg.mapping);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  common::writeFileAtomically(out + "/report.json", report(slam, st, stream.report(), seconds).dump() + "\n");
  const auto& s = slam.stats();
  std::cout << "map: " << s.scans << " scans, " << s.keyframes << " keyframes, " << s.loops_accepted
            << " loops accepted / " << s.loops_rejected << " rejected, " << seconds << " s -> " << out << "\n";
  return st.complete ? 0 : (common::stopRequested() ? 130 : 1);
}

}  // namespace

SLAMNAV_COMMAND("map", "build a map and trajectory from a log (2D lidar SLAM)",
                "map --config ini/slam-2d.ini --input FILE(.rawlog|.clf|.log)[.gz] --out DIR", runMap);

}  // namespace slamnav::app
