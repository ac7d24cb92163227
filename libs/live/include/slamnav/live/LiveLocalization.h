// Localization on a prior map as a slam::MapSession: the live run feeds it
// the same time-ordered measurements it would feed the SLAM session, and it
// runs libs/navigation's Localizer (odometry prediction + point-to-line ICP
// against the map, confidence, tracking / degraded / lost, global
// relocalization when the start is unknown or the robot is lost) on every
// scan of the chosen label, with the wheel odometry at the scan's stamp.
// Outputs (finish): trajectory.tum (the localized pose per scan, lost scans
// excluded), localization.csv (every scan: stamp, pose, confidence, fit,
// state, match status) and report.json (a "localization" block).
// Between scans it answers the navigator's questions: the pose now (the last
// localized pose moved by the odometry since) and the last scan's points in
// the current base frame.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "slamnav/common/Pose2.h"
#include "slamnav/navigation/Localizer.h"
#include "slamnav/slam/MapSession.h"
#include "slamnav/slam/WheelOdometryTracker.h"

namespace slamnav::sim {
class WorldMap;
}

namespace slamnav::live {

struct LocalizationOptions {
  std::optional<common::Pose2> initial_pose;  ///< none: global relocalization at the first scan
  std::string scan_label;                     ///< empty: the first 2D scan's label
  std::string map_path;                       ///< for the report
};

struct LocalizationStats {
  std::size_t scans = 0, tracking = 0, degraded = 0, lost = 0, lost_events = 0, relocalizations = 0,
              relocalization_failures = 0, without_odometry = 0;
  double confidence_sum = 0, confidence_min = 1, cpu_ms_sum = 0, cpu_ms_max = 0;
  double confidenceMean() const { return scans ? confidence_sum / scans : 0.0; }
  double cpuMsMean() const { return scans ? cpu_ms_sum / scans : 0.0; }
};

class LiveLocalization : public slam::MapSession {
 public:
  LiveLocalization(std::shared_ptr<const sim::WorldMap> map, const navigation::LocalizerParams& params,
                   LocalizationOptions options, std::string out_dir);
  ~LiveLocalization() override;

  void add(const io::Measurement& m) override;
  std::size_t frames() const override { return stats_.scans; }
  common::Json finish(const slam::RunInfo& info) override;
  std::string summary() const override;

  /// T_map_base now: the last localized pose moved by the odometry received
  /// since; nullopt before the first scan or while lost. With `now_s` (the
  /// devices' clock, seconds) the newest odometry is extrapolated with its
  /// measured velocity over the stream's latency (at most kMaxExtrapolationS).
  std::optional<common::Pose2> poseNow(std::optional<double> now_s = std::nullopt) const;
  static constexpr double kMaxExtrapolationS = 0.25;
  /// The last scan's returns (every one within the localizer's range limits) in the current base frame.
  std::vector<Eigen::Vector2d> obstaclesNow() const;
  /// Last estimate (nullptr before the first scan).
  const navigation::LocalizationEstimate* last() const { return have_estimate_ ? &last_ : nullptr; }
  const LocalizationStats& stats() const { return stats_; }

 private:
  void addScan(const io::Measurement& m);

  std::shared_ptr<const sim::WorldMap> world_;
  navigation::LocalizerParams params_;
  LocalizationOptions options_;
  std::string out_dir_;
  std::unique_ptr<navigation::Localizer> localizer_;
  slam::WheelOdometryTracker wheel_;
  std::optional<common::Pose2> odom_latest_;  ///< newest odometry pose received
  double odom_latest_stamp_s_ = 0;
  std::optional<std::pair<double, double>> odom_velocity_;  ///< its measured (v, w), when it has them
  common::Pose2 T_odom_at_scan_;              ///< odometry of the last scan
  std::vector<Eigen::Vector2d> scan_points_;  ///< every return of the last scan, base frame then
  navigation::LocalizationEstimate last_;
  bool have_estimate_ = false, have_odometry_ = false;
  LocalizationStats stats_;
  std::string csv_;
  std::vector<std::pair<double, common::Pose2>> trajectory_;
  std::string summary_;
};

}  // namespace slamnav::live
