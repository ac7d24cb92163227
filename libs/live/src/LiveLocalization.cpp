#include "slamnav/live/LiveLocalization.h"

#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CObservationOdometry.h>

#include <cstdio>

#include "slamnav/common/AtomicFile.h"
#include "slamnav/common/ThreadCpuClock.h"
#include "slamnav/eval/TumFile.h"
#include "slamnav/odometry/ScanConversion.h"
#include "slamnav/odometry/ScanPreprocessor.h"
#include "slamnav/planning/MrptGridAdapter.h"
#include "slamnav/sim/DiffDriveRobot.h"
#include "slamnav/sim/WorldMap.h"

namespace slamnav::live {
namespace {

}  // namespace

LiveLocalization::LiveLocalization(std::shared_ptr<const sim::WorldMap> map, const navigation::LocalizerParams& params,
                                   LocalizationOptions options, std::string out_dir)
    : world_(std::move(map)), params_(params), options_(std::move(options)), out_dir_(std::move(out_dir)) {
  auto lmap = std::make_shared<const navigation::LocalizationMap>(planning::fromMrpt(world_->grid()), params_);
  localizer_ = std::make_unique<navigation::Localizer>(std::move(lmap), params_);
  csv_ = "stamp,x,y,yaw,confidence,fit_quality,state,match_status,sigma_x_m,sigma_y_m,sigma_yaw_deg,relocalization\n";
}

LiveLocalization::~LiveLocalization() = default;

void LiveLocalization::add(const io::Measurement& m) {
  if (m.kind == io::SensorKind::WheelOdometry && m.odometry) {
    wheel_.addOdometry(m.stamp_s, *m.odometry);
    // The first odometry after scans localized without it: re-anchor the odometry frame at the current pose.
    if (!have_odometry_ && have_estimate_ && last_.valid()) {
      localizer_->setPose(last_.T_map_base, *m.odometry);
      T_odom_at_scan_ = *m.odometry;
    }
    have_odometry_ = true;
    odom_latest_ = *m.odometry;
    odom_latest_stamp_s_ = m.stamp_s;
    const auto* o = dynamic_cast<const mrpt::obs::CObservationOdometry*>(m.obs.get());
    odom_velocity_ = o && o->hasVelocities ? std::optional<std::pair<double, double>>(
                                                 {o->velocityLocal.vx, o->velocityLocal.omega})
                                           : std::nullopt;
  }
  if (m.kind != io::SensorKind::Scan2D) return;
  if (options_.scan_label.empty()) options_.scan_label = m.label;
  if (m.label == options_.scan_label) addScan(m);
}

void LiveLocalization::addScan(const io::Measurement& m) {
  auto scan = std::dynamic_pointer_cast<mrpt::obs::CObservation2DRangeScan>(m.obs);
  if (!scan) return;
  const double cpu0 = common::threadCpuMs();
  odometry::PolarScan polar = odometry::toPolarScan(*scan);
  polar.stamp_s = m.stamp_s;
  odometry::PreprocessParams pp;
  pp.min_range_m = params_.scan_min_range_m;
  pp.max_range_m = params_.scan_max_range_m;
  pp.voxel_size_m = params_.scan_voxel_m;
  const odometry::Points2 points = odometry::preprocessScan(polar, pp);
  // Without odometry the previous scan's odometry stands (a constant-position prediction).
  std::optional<common::Pose2> odo = wheel_.atScan(m.stamp_s, m.odometry);
  if (!odo) ++stats_.without_odometry;
  const common::Pose2 T_odom = odo ? *odo : T_odom_at_scan_;
  if (stats_.scans == 0) {
    if (options_.initial_pose) localizer_->setPose(*options_.initial_pose, T_odom);
    else localizer_->setUnknown(T_odom);
  }
  last_ = localizer_->update(m.stamp_s, T_odom, points);
  have_estimate_ = true;
  T_odom_at_scan_ = T_odom;
  if (!odom_latest_) odom_latest_ = T_odom;
  // The navigator's obstacles: every return (as the simulator's senseObstacles gives), not the decimated set.
  pp.decimation = "none";
  scan_points_ = odometry::preprocessScan(polar, pp);
  const double cpu = common::threadCpuMs() - cpu0;

  ++stats_.scans;
  stats_.cpu_ms_sum += cpu;
  stats_.cpu_ms_max = std::max(stats_.cpu_ms_max, cpu);
  stats_.confidence_sum += last_.confidence;
  stats_.confidence_min = std::min(stats_.confidence_min, last_.confidence);
  switch (last_.state) {
    case navigation::LocalizationState::Tracking: ++stats_.tracking; break;
    case navigation::LocalizationState::Degraded: ++stats_.degraded; break;
    case navigation::LocalizationState::Lost: ++stats_.lost; break;
  }
  stats_.lost_events += last_.became_lost;
  stats_.relocalizations += last_.relocalized;
  std::string reloc;
  if (last_.relocalization) {
    reloc = navigation::toString(last_.relocalization->status);
    stats_.relocalization_failures += !last_.relocalization->ok();
  }
  const auto& T = last_.T_map_base;
  const auto& C = last_.covariance;
  char buf[400];
  std::snprintf(buf, sizeof buf, "%.6f,%.4f,%.4f,%.5f,%.4f,%.4f,%s,%s,%.4f,%.4f,%.3f,%s\n", m.stamp_s, T.x, T.y, T.yaw,
                last_.confidence, last_.fit_quality, navigation::toString(last_.state).c_str(),
                odometry::toString(last_.match_status).c_str(), std::sqrt(std::max(0.0, C(0, 0))),
                std::sqrt(std::max(0.0, C(1, 1))), std::sqrt(std::max(0.0, C(2, 2))) * 180 / M_PI, reloc.c_str());
  csv_ += buf;
  if (last_.valid() && (trajectory_.empty() || m.stamp_s > trajectory_.back().first))
    trajectory_.emplace_back(m.stamp_s, T);
}

std::optional<common::Pose2> LiveLocalization::poseNow(std::optional<double> now_s) const {
  if (!have_estimate_ || !last_.valid()) return std::nullopt;
  common::Pose2 T_odom_now = odom_latest_ ? *odom_latest_ : T_odom_at_scan_;
  // The stream's latency (reorder window), bridged with the odometry's own velocity when its stamps
  // are on the caller's clock (a live device; never a replayed log).
  if (now_s && odom_velocity_ && odom_latest_) {
    const double dt = *now_s - odom_latest_stamp_s_;
    if (dt > 0 && dt <= kMaxExtrapolationS)
      T_odom_now = sim::integrateArc(T_odom_now, odom_velocity_->first, odom_velocity_->second, dt);
  }
  return last_.T_map_base * common::between(T_odom_at_scan_, T_odom_now);
}

std::vector<Eigen::Vector2d> LiveLocalization::obstaclesNow() const {
  const common::Pose2 T_now_scan =
      common::between(odom_latest_ ? *odom_latest_ : T_odom_at_scan_, T_odom_at_scan_);
  std::vector<Eigen::Vector2d> out;
  out.reserve(scan_points_.size());
  for (const auto& p : scan_points_) out.push_back(T_now_scan * p);
  return out;
}

common::Json LiveLocalization::finish(const slam::RunInfo& info) {
  eval::Trajectory t;
  for (const auto& [stamp, pose] : trajectory_) t.appendPlanar(stamp, pose);
  eval::writeTum(out_dir_ + "/trajectory.tum", t);
  common::writeFileAtomically(out_dir_ + "/localization.csv", csv_);
  using common::Json;
  Json j = slam::reportHeader("localization", info);
  j["seconds"] = info.seconds;
  Json l = Json::object();
  l["map"] = options_.map_path;
  l["scan_label"] = options_.scan_label;
  l["initial_pose"] = options_.initial_pose ? Json("given") : Json("global relocalization");
  l["scans"] = stats_.scans;
  l["tracking"] = stats_.tracking;
  l["degraded"] = stats_.degraded;
  l["lost"] = stats_.lost;
  l["lost_events"] = stats_.lost_events;
  l["relocalizations"] = stats_.relocalizations;
  l["relocalization_failures"] = stats_.relocalization_failures;
  l["scans_without_odometry"] = stats_.without_odometry;
  l["confidence_mean"] = stats_.confidenceMean();
  l["confidence_min"] = stats_.scans ? stats_.confidence_min : 0.0;
  l["cpu_ms_mean"] = stats_.cpuMsMean();
  l["cpu_ms_max"] = stats_.cpu_ms_max;
  l["final_state"] = have_estimate_ ? Json(navigation::toString(last_.state)) : Json();
  j["localization"] = l;
  Json files = Json::array();
  for (const char* f : {"trajectory.tum", "localization.csv", "report.json", "effective.ini"}) files.push(f);
  j["outputs"] = files;
  char buf[256];
  std::snprintf(buf, sizeof buf, "localized %zu scans (tracking %zu, degraded %zu, lost %zu), confidence mean %.2f min %.2f",
                stats_.scans, stats_.tracking, stats_.degraded, stats_.lost, stats_.confidenceMean(),
                stats_.scans ? stats_.confidence_min : 0.0);
  summary_ = buf;
  common::writeFileAtomically(out_dir_ + "/report.json", j.dump() + "\n");
  return j;
}

std::string LiveLocalization::summary() const { return summary_; }

}  // namespace slamnav::live
