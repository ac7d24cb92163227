#include "slamnav/odometry/LidarOdometry.h"

#include <algorithm>
#include <cmath>

namespace slamnav::odometry {

namespace {
KeyframeParams mapUpdateRule(const OdometryParams& p) {
  KeyframeParams k;
  k.min_distance_m = p.map_update_distance_m;
  k.min_angle_deg = p.map_update_angle_deg;
  return k;
}
// Wheel motion below these since the last registered scan: the robot stands still.
constexpr double kStandingM = 1e-3;
constexpr double kStandingRad = 1e-3;
// Beyond the reach of a point: the likelihood field's 3 sigma plus a cell.
constexpr double kRecoveryMarginM = 0.5;
// A cropped recovery grid is reused while the prior stays this close to where it was built ...
constexpr double kRecoverySlackM = 2.0;
// ... for at most this many map insertions (measured on the six bench logs: same
// trajectories as rebuilding it after every insertion, 2-7 % less CPU).
constexpr int kRecoveryGridMaxInsertions = 3;
common::Pose2 scaled(const common::Pose2& d, double s) { return {s * d.x, s * d.y, s * d.yaw}; }
WideSearchParams recoveryWindow(const OdometryParams& p) {
  WideSearchParams w;
  w.linear_window_m = p.recovery_linear_window_m;
  w.angular_window_deg = p.recovery_angular_window_deg;
  w.levels = 5;
  w.min_score = 0.0;
  return w;
}
bool better(const MatchResult& a, const MatchResult& b) {
  if (a.success() != b.success()) return a.success();
  // Clearly better only: a retry that merely ties keeps the prior's basin.
  return a.overlap > b.overlap + 0.05 || (a.overlap > b.overlap - 0.01 && a.fitness_m < 0.8 * b.fitness_m);
}
}  // namespace

LidarOdometry::LidarOdometry(const OdometryParams& params, const MatcherParams& matcher)
    : params_(params),
      matcher_(makeScanMatcher(matcher)),
      recovery_(recoveryWindow(params), matcher),
      threshold_(params.initial_threshold_m, params.min_threshold_m, params.max_threshold_m,
                 params.threshold_range_m, params.min_motion_m),
      map_updates_(mapUpdateRule(params)),
      local_map_({params.local_map_max_scans, params.local_map_radius_m, params.local_map_voxel_m,
                  params.normal_radius_m}) {}

LidarOdometry::Prediction LidarOdometry::predict(double stamp_s,
                                                 const std::optional<common::Pose2>& wheel_T_prev_curr) const {
  if (!last_stamp_s_) return {T_odom_base_, PredictionSource::None};
  if (wheel_T_prev_curr && params_.use_wheel_prior) return {T_odom_base_ * *wheel_T_prev_curr, PredictionSource::Wheel};
  return {constantVelocity(stamp_s), PredictionSource::ConstantVelocity};
}

common::Pose2 LidarOdometry::constantVelocity(double stamp_s) const {
  // Repeat the last motion, rescaled to this frame's interval.
  const double dt = last_stamp_s_ ? stamp_s - *last_stamp_s_ : 0.0;
  const double s = (last_dt_s_ > 0 && dt > 0) ? std::min(dt / last_dt_s_, 3.0) : 1.0;
  return T_odom_base_ * scaled(last_delta_, s);
}

void LidarOdometry::advance(const common::Pose2& T_new, double stamp_s) {
  if (last_stamp_s_) {
    last_delta_ = common::between(T_odom_base_, T_new);
    last_dt_s_ = stamp_s - *last_stamp_s_;
  }
  T_odom_base_ = T_new;
  last_stamp_s_ = stamp_s;
}

MatchResult LidarOdometry::registerScan(const Points2& points_base, const common::Pose2& prior, double pairing_m,
                                        bool& recovered) const {
  const MatchTarget& map = *local_map_.target();
  MatchResult r = matcher_->match(points_base, map, prior, pairing_m);
  recovered = false;
  if (params_.recovery_overlap <= 0 || (r.success() && r.overlap >= params_.recovery_overlap)) return r;
  // Poor fit: the prior may be outside the basin. Retry from the best pose of
  // a correlative search around it; keep whichever fits better.
  // Only map points that a source point can reach from the search window
  // score; the grid covers those (plus slack, so the next scans reuse it).
  double reach_m = 0;
  for (const auto& p : points_base) reach_m = std::max(reach_m, p.norm());
  reach_m += std::sqrt(2.0) * params_.recovery_linear_window_m + kRecoveryMarginM;
  const Eigen::Vector2d centre = prior.translation();
  if (!recovery_grid_ || (centre - recovery_centre_).norm() + reach_m > recovery_reach_m_) {
    recovery_centre_ = centre;
    recovery_reach_m_ = reach_m + kRecoverySlackM;
    Points2 near;
    for (const auto& q : map.points())
      if ((q - centre).squaredNorm() <= recovery_reach_m_ * recovery_reach_m_) near.push_back(q);
    recovery_grid_ = std::make_unique<LikelihoodGrid>(recovery_.gridFor(near));
    recovery_grid_age_ = 0;
  }
  const WideSearchResult s = recovery_.search(points_base, *recovery_grid_, prior);
  if (!s.found) return r;
  MatchResult retry = matcher_->match(points_base, map, s.T_target_source, pairing_m);
  if (!better(retry, r)) return r;
  recovered = true;
  return retry;
}

LidarOdometry::Gate LidarOdometry::gate(double stamp_s, const std::optional<common::Pose2>& wheel_T_prev_curr) const {
  if (params_.gate_distance_m <= 0 || !wheel_T_prev_curr || !params_.use_wheel_prior || !last_stamp_s_ ||
      local_map_.target() == nullptr)
    return Gate::Register;
  const common::Pose2 m = wheel_since_registered_ * *wheel_T_prev_curr;
  if (!previous_increment_small_ || !isSmall(m) || stamp_s - registered_stamp_s_ >= params_.gate_max_interval_s)
    return Gate::Register;
  return std::hypot(m.x, m.y) < kStandingM && std::abs(m.yaw) < kStandingRad ? Gate::Standing : Gate::Gated;
}

bool LidarOdometry::isSmall(const common::Pose2& wheel_motion) const {
  return std::hypot(wheel_motion.x, wheel_motion.y) < params_.gate_distance_m &&
         std::abs(wheel_motion.yaw) < params_.gate_angle_deg * M_PI / 180.0;
}

OdometryResult LidarOdometry::registerFrame(const Points2& points_base, double stamp_s,
                                            const std::optional<common::Pose2>& wheel_T_prev_curr) {
  OdometryResult out;
  const Gate g = gate(stamp_s, wheel_T_prev_curr);
  previous_increment_small_ = wheel_T_prev_curr && isSmall(*wheel_T_prev_curr);
  if (g != Gate::Register) {
    // Gated: the wheel increment is the pose change; nothing is matched or inserted.
    wheel_since_registered_ = wheel_since_registered_ * *wheel_T_prev_curr;
    out.T_odom_base = out.T_odom_base_predicted = T_odom_base_ * *wheel_T_prev_curr;
    out.prediction = PredictionSource::Wheel;
    out.gated = true;
    out.standing = g == Gate::Standing;
    advance(out.T_odom_base, stamp_s);
    return out;
  }
  wheel_since_registered_ = common::Pose2();
  registered_stamp_s_ = stamp_s;
  // 1. Prior: wheel increment, else constant velocity.
  const Prediction pred = predict(stamp_s, wheel_T_prev_curr);
  out.T_odom_base_predicted = pred.T_odom_base;
  out.prediction = pred.source;
  out.T_odom_base = pred.T_odom_base;
  // 2. Register against the local map within the adaptive pairing distance.
  out.pairing_distance_m = threshold_.pairingDistance();
  if (local_map_.target() != nullptr) {
    out.match = registerScan(points_base, pred.T_odom_base, out.pairing_distance_m, out.recovered);
    // A wheel prior that turns differently from the motion so far (a missed
    // odometry update in a fast turn) may start outside the basin: also match
    // from the constant-velocity prior and keep the clearly better result.
    if (pred.source == PredictionSource::Wheel && params_.prior_check_deg > 0) {
      const common::Pose2 cv = constantVelocity(stamp_s);
      if (std::abs(common::between(pred.T_odom_base, cv).yaw) > params_.prior_check_deg * M_PI / 180.0) {
        bool recovered = false;
        MatchResult alt = registerScan(points_base, cv, out.pairing_distance_m, recovered);
        if (better(alt, out.match)) out.match = alt, out.recovered = recovered, out.from_velocity_prior = true;
      }
    }
    out.registered = out.match.success();
    if (out.registered) out.T_odom_base = out.match.T_target_source;
  }
  // 3. Learn how wrong the prior was (only from registered frames).
  if (out.registered) {
    const common::Pose2 motion = common::between(T_odom_base_, out.T_odom_base);
    threshold_.update(common::between(pred.T_odom_base, out.T_odom_base), std::hypot(motion.x, motion.y));
  }
  // 4. Motion model and local map.
  advance(out.T_odom_base, stamp_s);
  if (map_updates_.update(out.T_odom_base, stamp_s, 0.0) != KeyframeReason::None || local_map_.empty()) {
    local_map_.insert(points_base, out.T_odom_base);
    // The recovery grid (coarse search only; the retry's ICP runs on the current
    // map) serves a few insertions before it is built again on demand.
    if (++recovery_grid_age_ > kRecoveryGridMaxInsertions) recovery_grid_.reset();
    out.map_updated = true;
  }
  return out;
}

}  // namespace slamnav::odometry
