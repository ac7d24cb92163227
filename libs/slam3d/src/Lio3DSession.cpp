#include "Lio3DSession.h"

#include <mrpt/obs/CObservationIMU.h>

#include <unistd.h>

#include <fstream>
#include <iostream>
#include <sstream>

#include "Lio3DOutputs.h"
#include "slamnav/common/AtomicFile.h"
#include "slamnav/common/PeakMemory.h"
#include "slamnav/io/CloudPoints.h"
#include "slamnav/odometry3d/Deskew.h"

namespace slamnav::slam3d {

using io::SensorKind;

namespace {
constexpr std::size_t kMemorySampleSweeps = 50;

/// Resident set size now (Linux /proc/self/statm), 0 when unavailable.
double currentRssMiB() {
  std::ifstream in("/proc/self/statm");
  long pages = 0, resident = 0;
  if (!(in >> pages >> resident)) return 0.0;
  return double(resident) * double(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}
}  // namespace

void Lio3DSession::sampleMemory() {
  const std::size_t n = lio_.stats().sweeps;
  if (!memory_.empty() && memory_.back().sweep == n) return;
  memory_.push_back({n, lio_.localMapPoints(), lio_.stats().keyframes, currentRssMiB(),
                     double(lio_.keyframeClouds().pointsInMemory()) * 3.0 * sizeof(float) / (1024.0 * 1024.0)});
}

Lio3DSession::Lio3DSession(const Lio3DConfig& cfg, const io::IngestParams&, std::string out_dir)
    : cfg_(cfg),
      out_dir_(std::move(out_dir)),
      lio_(cfg),
      cloud_label_(cfg.lio.cloud_label),
      imu_label_(cfg.lio.imu_label),
      gnss_label_(cfg.lio.gnss_label),
      wheel_label_(cfg.lio.wheel_label) {}

bool Lio3DSession::accept(const io::Measurement& m, std::string& label) {
  if (label.empty()) label = m.label;
  return m.label == label;
}

void Lio3DSession::add(const io::Measurement& m) {
  if (m.kind == SensorKind::Imu && accept(m, imu_label_)) {
    const auto* o = dynamic_cast<const mrpt::obs::CObservationIMU*>(m.obs.get());
    using namespace mrpt::obs;
    if (!o || !o->has(IMU_WX) || !o->has(IMU_X_ACC)) {
      ++imu_without_data_;
      return;
    }
    const Eigen::Matrix3d R = m.T_base_sensor.linear();  // axes into base; the lever arm goes to the IMU factors
    imu::ImuSample s;
    s.stamp_s = m.stamp_s;
    s.gyro_radps = R * Eigen::Vector3d(o->get(IMU_WX), o->get(IMU_WY), o->get(IMU_WZ));
    s.accel_mps2 = R * Eigen::Vector3d(o->get(IMU_X_ACC), o->get(IMU_Y_ACC), o->get(IMU_Z_ACC));
    if (imu_samples_++ == 0) first_imu_s_ = m.stamp_s;
    last_imu_s_ = m.stamp_s;
    lio_.addImu(s, m.T_base_sensor.translation());
    return;
  }
  if (m.kind == SensorKind::Gnss && accept(m, gnss_label_)) {
    const auto fix = io::gnssFix(m);
    if (!fix || fix->fix_quality < cfg_.gnss.min_fix_quality) {
      ++gnss_without_fix_;
      return;
    }
    const double scale = cfg_.gnss.use_hdop && fix->hdop > 0 ? fix->hdop : 1.0;
    const double sh = cfg_.gnss.sigma_horizontal_m * scale;
    const double sv = cfg_.gnss.sigma_vertical_m * scale * (fix->has_altitude ? 1.0 : 1000.0);
    lio_.addGnss(m.stamp_s, enu_.toEnu(*fix), Eigen::Vector3d(sh, sh, sv), m.T_base_sensor.translation());
    return;
  }
  if (m.kind == SensorKind::WheelOdometry && m.odometry && accept(m, wheel_label_)) {
    lio_.addWheelOdometry(m.stamp_s, *m.odometry);
    return;
  }
  if (m.kind != SensorKind::Cloud3D || !accept(m, cloud_label_)) return;
  io::TimedCloud tc = io::timedCloudInSensorFrame(m);
  if (tc.xyz.cols() == 0) {
    ++empty_sweeps_;
    return;
  }
  odometry3d::Cloud3 c;
  c.xyz = std::move(tc.xyz);
  c.time_s = std::move(tc.time_s);
  c.ring = std::move(tc.ring);
  c.intensity = std::move(tc.intensity);
  c.stamp_s = m.stamp_s;
  if (!c.hasTime()) {
    c = odometry3d::assignTimesByAzimuth(c, cfg_.lio.sweep_period_s, /*clockwise=*/true);
    ++sweeps_timed_by_azimuth_;
  }
  if (lio_.stats().sweeps == 0) first_sweep_s_ = m.stamp_s;
  last_sweep_s_ = m.stamp_s;
  lio_.addSweep(odometry3d::transformCloud(c, m.T_base_sensor));
  if (lio_.stats().sweeps >= next_memory_sample_) {
    sampleMemory();
    next_memory_sample_ = lio_.stats().sweeps + kMemorySampleSweeps;
  }
}

common::Json Lio3DSession::finish(const slam::RunInfo& info) {
  const auto t0 = std::chrono::steady_clock::now();
  lio_.finish();
  sampleMemory();
  writeLio3DOutputs(out_dir_, lio_, cfg_.lio.map_voxel_m);
  slam::RunInfo done = info;
  done.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  seconds_ = done.seconds;
  common::Json j = report(done);
  common::writeFileAtomically(out_dir_ + "/report.json", j.dump() + "\n");
  for (const auto& w : lio_.stats().warnings) std::cerr << "slamnav map: warning: " << w << "\n";
  return j;
}

common::Json Lio3DSession::report(const slam::RunInfo& info) const {
  const Lio3DStats& s = lio_.stats();
  common::Json j = slam::reportHeader("lio3d", info);
  j["cloud_label"] = cloud_label_;
  j["imu_label"] = imu_label_;
  j["gnss_label"] = gnss_label_;
  j["wheel_label"] = wheel_label_;
  j["sweeps"] = s.sweeps;
  j["empty_sweeps"] = empty_sweeps_;
  j["sweeps_timed_by_azimuth"] = sweeps_timed_by_azimuth_;
  j["keyframes"] = s.keyframes;
  j["registration_failures"] = s.registration_failures;
  j["degenerate_sweeps"] = s.degenerate;
  j["degenerate_edges"] = s.degenerate_edges;
  j["register_at"] = cfg_.lio.register_at;
  j["wheel_readings"] = s.wheel_readings;
  j["wheel_predicted_sweeps"] = s.wheel_predicted;
  j["wheel_factors"] = s.wheel_factors;
  j["keyframe_cloud_points"] = s.keyframe_cloud_points;
  j["keyframe_cloud_mib"] = double(s.keyframe_cloud_points) * 3.0 * sizeof(float) / (1024.0 * 1024.0);
  j["keyframe_cloud_mib_in_memory"] =
      double(lio_.keyframeClouds().pointsInMemory()) * 3.0 * sizeof(float) / (1024.0 * 1024.0);
  j["keyframe_cloud_mib_spilled"] = double(lio_.keyframeClouds().spilledBytes()) / (1024.0 * 1024.0);
  common::Json term = common::Json::object();
  for (const auto& [name, n] : s.terminations) term[name] = n;
  j["registration_terminations"] = term;
  j["imu_samples"] = imu_samples_;
  j["imu_without_gyro_or_accel"] = imu_without_data_;
  j["imu_static_init"] = s.static_init;
  j["imu_deskewed_sweeps"] = s.imu_deskewed;
  j["imu_predicted_sweeps"] = s.imu_predicted;
  j["imu_translation_predicted_sweeps"] = s.imu_translation_predicted;
  j["imu_fallback_sweeps"] = s.imu_fallback;
  const double imu_hz = last_imu_s_ > first_imu_s_ ? (imu_samples_ - 1) / (last_imu_s_ - first_imu_s_) : 0.0;
  const double lidar_hz = last_sweep_s_ > first_sweep_s_ ? (s.sweeps - 1) / (last_sweep_s_ - first_sweep_s_) : 0.0;
  j["imu_rate_hz"] = imu_hz;
  j["lidar_rate_hz"] = lidar_hz;
  j["imu_rate_ok"] = imu_samples_ == 0 || lidar_hz == 0 || imu_hz >= 2.0 * lidar_hz;
  j["gnss_fixes"] = s.gnss_fixes;
  j["gnss_without_fix"] = gnss_without_fix_;
  j["gnss_aligned"] = s.gnss_aligned;
  j["gnss_factors"] = s.gnss_factors;
  j["gnss_gated"] = s.gnss_gated;
  j["imu_factors"] = lio_.graph().counts().imu;
  j["loop_candidates"] = s.loop_candidates;
  j["loops_accepted"] = s.loops_accepted;
  j["loops_rejected"] = s.loops_rejected;
  j["max_local_map_points"] = s.max_local_map_points;
  j["final_chi2"] = s.final_chi2;
  j["final_termination"] = s.final_termination;
  j["sweep_seconds_mean"] = s.sweeps ? s.sweep_seconds_sum / double(s.sweeps) : 0.0;
  j["sweep_seconds_max"] = s.sweep_seconds_max;
  j["sweep_cpu_seconds_mean"] = s.sweeps ? s.sweep_cpu_seconds_sum / double(s.sweeps) : 0.0;
  j["sweep_cpu_seconds_p95"] = s.sweepSecondsQuantile(0.95);
  {  // where the per-sweep CPU goes: mean ms per sweep by stage
    const double n = s.sweeps ? double(s.sweeps) : 1.0;
    const Lio3DStageTimes& t = s.stage_cpu_s;
    common::Json st = common::Json::object();
    st["deskew"] = 1e3 * t.deskew / n;
    st["preprocess"] = 1e3 * t.preprocess / n;
    st["registration"] = 1e3 * t.registration / n;
    st["keyframe_graph"] = 1e3 * t.keyframe / n;
    st["loop_search"] = 1e3 * t.loop_search / n;
    st["loop_submap"] = 1e3 * t.loop_submap / n;
    st["loop_align"] = 1e3 * t.loop_align / n;
    st["loop_solve"] = 1e3 * t.loop_solve / n;
    st["other"] = 1e3 * t.other / n;
    j["stage_cpu_ms_per_sweep"] = st;
  }
  j["loop_searches"] = s.loop_searches;
  // Memory over the run: first / middle / last sample (flat keys for scripts) and every sample.
  common::Json mem = common::Json::array();
  for (const auto& m : memory_) {
    common::Json o = common::Json::object();
    o["sweep"] = m.sweep;
    o["local_map_points"] = m.local_map_points;
    o["keyframes"] = m.keyframes;
    o["rss_mib"] = m.rss_mib;
    o["keyframe_cloud_mib_in_memory"] = m.keyframe_cloud_mib_in_memory;
    mem.push(o);
  }
  j["memory_samples"] = mem;
  if (!memory_.empty()) {
    const MemorySample* at[3] = {&memory_.front(), &memory_[memory_.size() / 2], &memory_.back()};
    const char* name[3] = {"first", "mid", "last"};
    for (int i = 0; i < 3; ++i) {
      j[std::string("local_map_points_") + name[i]] = at[i]->local_map_points;
      j[std::string("rss_mib_") + name[i]] = at[i]->rss_mib;
      j[std::string("keyframes_") + name[i]] = at[i]->keyframes;
    }
  }
  j["seconds"] = info.seconds;
  j["sweeps_per_second"] = info.seconds > 0 ? double(s.sweeps) / info.seconds : 0.0;
  j["peak_rss_mib"] = common::peakRssMiB();
  common::Json w = common::Json::array();
  for (const auto& x : s.warnings) w.push(x);
  j["warnings"] = w;
  return j;
}

std::string Lio3DSession::summary() const {
  const Lio3DStats& s = lio_.stats();
  std::ostringstream o;
  o << s.sweeps << " sweeps, " << s.keyframes << " keyframes, " << s.loops_accepted << " loops accepted / "
    << s.loops_rejected << " rejected, " << s.gnss_factors << " GNSS factors, " << seconds_ << " s";
  return o.str();
}

}  // namespace slamnav::slam3d
