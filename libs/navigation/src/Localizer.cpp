#include "slamnav/navigation/Localizer.h"

#include <cmath>

#include "slamnav/navigation/MatchConfidence.h"
#include "slamnav/odometry/IcpMatcher.h"

namespace slamnav::navigation {

std::string toString(LocalizationState s) {
  switch (s) {
    case LocalizationState::Tracking: return "tracking";
    case LocalizationState::Degraded: return "degraded";
    case LocalizationState::Lost: return "lost";
  }
  return "?";
}

namespace {

odometry::MatcherParams trackingParams(const LocalizerParams& p) {
  odometry::MatcherParams m;
  m.method = "icp_point_to_line";
  m.max_iterations = p.max_iterations;
  m.max_correspondence_m = p.max_correspondence_m;
  m.inlier_distance_m = p.inlier_distance_m;
  m.min_overlap = 0.0;  // the confidence judges overlap and fitness
  m.max_fitness_m = 10 * p.fitness_scale_m;
  m.max_correction_m = 2 * p.max_jump_m;
  m.max_correction_deg = 2 * p.max_jump_deg;
  return m;
}

// Dead reckoning: the covariance grows with the odometry increment.
Eigen::Matrix3d grown(const Eigen::Matrix3d& c, const common::Pose2& d) {
  const double s = std::hypot(d.x, d.y);
  Eigen::Matrix3d q = Eigen::Matrix3d::Zero();
  q(0, 0) = q(1, 1) = std::pow(0.05 * s, 2) + 1e-6;
  q(2, 2) = std::pow(0.05 * std::abs(d.yaw) + 0.01 * s, 2) + 1e-8;
  return c + q;
}

}  // namespace

Localizer::Localizer(std::shared_ptr<const LocalizationMap> map, const LocalizerParams& params)
    : map_(std::move(map)), params_(params) {
  params_.validate();
}

void Localizer::setPose(const common::Pose2& T_map_base, const common::Pose2& T_odom_base) {
  T_map_base_ = T_map_base, T_odom_prev_ = T_odom_base;
  covariance_ = Eigen::Vector3d(0.01, 0.01, 0.001).asDiagonal();
  state_ = LocalizationState::Tracking;
  bad_in_row_ = 0;
}

void Localizer::setUnknown(const common::Pose2& T_odom_base) {
  T_odom_prev_ = T_odom_base;
  state_ = LocalizationState::Lost;
  bad_in_row_ = 0;
  last_attempt_s_ = -1e300;
}

void Localizer::tryRelocalize(const odometry::Points2& scan, LocalizationEstimate& e) {
  if (e.stamp_s - last_attempt_s_ < params_.reloc_period_s) return;
  last_attempt_s_ = e.stamp_s;
  e.relocalization = relocalize(scan, *map_, params_);
  if (!e.relocalization->ok()) return;
  T_map_base_ = e.relocalization->T_map_base;
  covariance_ = e.relocalization->covariance;
  state_ = LocalizationState::Tracking;
  bad_in_row_ = 0;
  e.relocalized = true;
  e.confidence = e.relocalization->confidence;
}

LocalizationEstimate Localizer::update(double stamp_s, const common::Pose2& T_odom_base,
                                       const odometry::Points2& scan) {
  LocalizationEstimate e;
  e.stamp_s = stamp_s;
  // 1. Prediction by the odometry increment.
  const common::Pose2 d = common::between(T_odom_prev_, T_odom_base);
  T_odom_prev_ = T_odom_base;
  T_map_base_ = T_map_base_ * d;
  covariance_ = grown(covariance_, d);
  if (state_ != LocalizationState::Lost) {
    // 2. Correction by the scan-to-map match, unless it is bad.
    const odometry::IcpMatcher icp(trackingParams(params_), /*point_to_line=*/true);
    const odometry::MatchResult m = icp.match(scan, map_->target(), T_map_base_);
    e.match_status = m.status;
    e.confidence = matchConfidence(m, params_, covariance_);
    e.fit_quality = matchFitQuality(m, params_);
    const common::Pose2 c = common::between(T_map_base_, m.T_target_source);
    const bool jump = std::hypot(c.x, c.y) > params_.max_jump_m || std::abs(c.yaw) > params_.max_jump_deg * M_PI / 180;
    const bool bad = !m.success() || jump || e.fit_quality < params_.lost_below;
    if (!bad) T_map_base_ = m.T_target_source, covariance_ = posteriorCovariance(m, covariance_);
    bad_in_row_ = bad ? bad_in_row_ + 1 : 0;
    // 3. State with hysteresis.
    if (bad_in_row_ >= params_.lost_after_scans) {
      state_ = LocalizationState::Lost;
      e.became_lost = true;
      last_attempt_s_ = -1e300;
    } else if (bad || e.confidence < params_.degraded_below) {
      state_ = LocalizationState::Degraded;
    } else if (state_ == LocalizationState::Degraded && e.confidence >= params_.recover_above) {
      state_ = LocalizationState::Tracking;
    }
  }
  // 4. Lost: global relocalization (now, then once per period).
  if (state_ == LocalizationState::Lost) {
    e.confidence = 0;
    tryRelocalize(scan, e);
  }
  e.T_map_base = T_map_base_;
  e.covariance = covariance_;
  e.state = state_;
  last_ = e;
  return e;
}

}  // namespace slamnav::navigation
