// Localization on a prior map, as a pure core: odometry pose + scan in, pose,
// covariance, confidence and state out.
//   tracking: the odometry increment predicts the pose, point-to-line ICP of
//             the scan against the map corrects it (odometry's IcpMatcher);
//   degraded: confidence below degraded_below (back to tracking at
//             recover_above); a bad scan (failed match, fit quality below
//             lost_below, or a correction beyond max_jump_*: inconsistent with
//             odometry) keeps the prediction;
//   lost:     lost_after_scans bad scans in a row, or the pose unknown at
//             start-up; global relocalization (GlobalRelocalizer) is tried at
//             once and then every reloc_period_s until it succeeds.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "slamnav/navigation/GlobalRelocalizer.h"
#include "slamnav/odometry/MatchResult.h"

namespace slamnav::navigation {

enum class LocalizationState { Tracking, Degraded, Lost };
std::string toString(LocalizationState s);

struct LocalizationEstimate {
  double stamp_s = 0;
  common::Pose2 T_map_base;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();  ///< x, y, yaw
  double confidence = 0;                                      ///< see MatchConfidence.h
  double fit_quality = 0;                                     ///< overlap and fitness only
  LocalizationState state = LocalizationState::Lost;
  odometry::MatchStatus match_status = odometry::MatchStatus::TooFewPoints;  ///< of the tracking match
  bool became_lost = false;   ///< this update declared the robot lost
  bool relocalized = false;   ///< this update ended lost with a successful global relocalization
  std::optional<RelocalizationResult> relocalization;  ///< attempted in this update
  bool valid() const { return state != LocalizationState::Lost; }
};

class Localizer {
 public:
  Localizer(std::shared_ptr<const LocalizationMap> map, const LocalizerParams& params);

  /// Known pose: track from here.
  void setPose(const common::Pose2& T_map_base, const common::Pose2& T_odom_base);
  /// Unknown pose (start-up): the next update relocalizes globally.
  void setUnknown(const common::Pose2& T_odom_base);
  /// One scan (decimated points in the base frame) with the odometry pose at its stamp.
  LocalizationEstimate update(double stamp_s, const common::Pose2& T_odom_base, const odometry::Points2& scan_base);

  const LocalizationEstimate& last() const { return last_; }
  const LocalizationMap& map() const { return *map_; }

 private:
  void tryRelocalize(const odometry::Points2& scan_base, LocalizationEstimate& e);

  std::shared_ptr<const LocalizationMap> map_;
  LocalizerParams params_;
  common::Pose2 T_map_base_, T_odom_prev_;
  Eigen::Matrix3d covariance_ = Eigen::Matrix3d::Identity();
  LocalizationState state_ = LocalizationState::Lost;
  int bad_in_row_ = 0;
  double last_attempt_s_ = -1e300;
  LocalizationEstimate last_;
};

}  // namespace slamnav::navigation
