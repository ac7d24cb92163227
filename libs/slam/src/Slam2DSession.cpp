#include "Slam2DSession.h"

#include <mrpt/obs/CObservation2DRangeScan.h>

#include <chrono>
#include <sstream>

#include "slamnav/common/AtomicFile.h"
#include "slamnav/common/PeakMemory.h"
#include "slamnav/odometry/ScanConversion.h"
#include "slamnav/slam/Slam2DOutputs.h"

namespace slamnav::slam {

Slam2DSession::Slam2DSession(const MapConfig& cfg, std::string out_dir)
    : mapping_(cfg.mapping), out_dir_(std::move(out_dir)), scan_label_(cfg.pipeline.scan_label), slam_(cfg.slam2d) {}

void Slam2DSession::add(const io::Measurement& m) {
  if (m.kind == io::SensorKind::WheelOdometry && m.odometry) wheel_.addOdometry(m.stamp_s, *m.odometry);
  if (m.kind != io::SensorKind::Scan2D) return;
  if (scan_label_.empty()) scan_label_ = m.label;
  if (m.label != scan_label_) return;
  auto scan = std::dynamic_pointer_cast<mrpt::obs::CObservation2DRangeScan>(m.obs);
  if (!scan) return;
  odometry::PolarScan polar = odometry::toPolarScan(*scan);
  polar.stamp_s = m.stamp_s;
  if (slam_.addScan(polar, wheel_.atScan(m.stamp_s, m.odometry)).keyframe) keyframe_scans_.push_back(scan);
}

common::Json Slam2DSession::finish(const RunInfo& info) {
  const auto t0 = std::chrono::steady_clock::now();
  slam_.finish();
  writeSlam2DOutputs(out_dir_, slam_, keyframe_scans_, mapping_);
  RunInfo done = info;  // the run's time includes the final solve and the writing
  done.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  seconds_ = done.seconds;
  common::Json j = report(done);
  common::writeFileAtomically(out_dir_ + "/report.json", j.dump() + "\n");
  return j;
}

common::Json Slam2DSession::report(const RunInfo& info) const {
  const auto& s = slam_.stats();
  common::Json j = reportHeader("lidar2d", info);
  j["scans"] = s.scans;
  j["keyframes"] = s.keyframes;
  j["registration_failures"] = s.registration_failures;
  j["scans_gated"] = s.scans_gated;
  j["loop_candidates"] = s.loop_candidates;
  j["loops_accepted"] = s.loops_accepted;
  j["loops_rejected"] = s.loops_rejected;
  j["loops_removed_inconsistent"] = s.loops_removed;
  j["optimizations"] = s.optimizations;
  j["scans_refined"] = s.scans_refined;
  j["final_chi2"] = s.final_chi2;
  j["final_termination"] = s.final_termination;
  j["seconds"] = info.seconds;
  j["scans_per_second"] = info.seconds > 0 ? static_cast<double>(s.scans) / info.seconds : 0.0;
  j["peak_rss_mib"] = common::peakRssMiB();
  return j;
}

std::string Slam2DSession::summary() const {
  const auto& s = slam_.stats();
  std::ostringstream o;
  o << s.scans << " scans, " << s.keyframes << " keyframes, " << s.loops_accepted << " loops accepted / "
    << s.loops_rejected << " rejected, " << seconds_ << " s";
  return o.str();
}

}  // namespace slamnav::slam
