// 2D lidar odometry: scan-to-local-map registration in the odom frame, in the
// manner of KISS-ICP (predict, adaptive pairing distance, register, update map),
// with the wheel-odometry increment as the prior when present and a constant-
// velocity model otherwise. Directions the scan cannot constrain (corridors)
// keep the prior. INI section [odometry]; the matcher comes from [matcher].
//
// Wiring (values only, no I/O):
//   LidarOdometry odo(loader.load<OdometryParams>("odometry"), loader.load<MatcherParams>("matcher"));
//   const auto pts = preprocessScan(toPolarScan(obs), pre);   // or a PolarScan from a CARMEN reader
//   const OdometryResult r = odo.registerFrame(pts, stamp_s, wheel_T_prev_curr);  // nullopt: no wheels
//   r.T_odom_base; r.match.information (3x3, body frame) sizes the odometry edge;
//   KeyframeSelector (section [keyframes]) picks pose-graph nodes; CorrelativeMatcher
//   (e.g. [loop_search]) verifies loop candidates against a submap MatchTarget.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "slamnav/odometry/AdaptiveThreshold.h"
#include "slamnav/odometry/CorrelativeMatcher.h"
#include "slamnav/odometry/KeyframeSelector.h"
#include "slamnav/odometry/LocalMap.h"
#include "slamnav/odometry/ScanMatcher.h"

namespace slamnav::odometry {

struct OdometryParams {
  double initial_threshold_m = 1.0;  ///< pairing distance before any statistics
  double min_threshold_m = 0.15;
  double max_threshold_m = 2.0;
  double threshold_range_m = 10.0;   ///< lever arm of yaw errors in the adaptive threshold
  double min_motion_m = 0.02;        ///< motions below this do not feed the threshold
  int local_map_max_scans = 20;
  double local_map_radius_m = 25.0;
  double local_map_voxel_m = 0.05;
  double normal_radius_m = 0.5;
  double map_update_distance_m = 0.2;  ///< insert the scan into the local map after this motion
  double map_update_angle_deg = 5.0;   ///< ... or this turn
  bool use_wheel_prior = true;         ///< false: ignore wheel increments, constant velocity
  /// Recovery: a registration with less overlap than this is retried from the
  /// best pose of a correlative search around the prior (fast turns, bad priors).
  /// Measured on the six bench logs: 0.6 gives the same trajectories as 0.8 (Intel
  /// raw: ATE 0.071 vs 0.072, max 0.24 vs 0.64 m) for ~10 % less CPU; 0 loses ACES.
  double recovery_overlap = 0.6;
  double recovery_linear_window_m = 0.5;
  double recovery_angular_window_deg = 20.0;
  /// A wheel prior whose yaw differs from the constant-velocity prior's by more
  /// than this is checked: the scan is matched from both, the clearly better
  /// match is kept (0 = wheel prior only).
  double prior_check_deg = 0.0;
  /// Motion gating (gmapping's linearUpdate / Cartographer's motion filter, per
  /// scan): while the wheel motion accumulated since the last registered scan
  /// stays below gate_distance_m and gate_angle_deg and less than
  /// gate_max_interval_s has passed, a scan is not matched: its pose is the last
  /// registered pose composed with that wheel motion (no map insertion, no
  /// keyframe). Needs wheel increments (and use_wheel_prior); 0 = off.
  double gate_distance_m = 0.0;
  double gate_angle_deg = 0.0;
  double gate_max_interval_s = 1.0;

  template <class V>
  void visit(V& v) {
    v.field("initial_threshold_m", initial_threshold_m, "first pairing distance", config::positive());
    v.field("min_threshold_m", min_threshold_m, "pairing distance floor", config::positive());
    v.field("max_threshold_m", max_threshold_m, "pairing distance ceiling", config::positive());
    v.field("threshold_range_m", threshold_range_m, "yaw lever arm of the threshold", config::positive());
    v.field("min_motion_m", min_motion_m, "smaller motions do not adapt the threshold", config::nonNegative());
    v.field("local_map_max_scans", local_map_max_scans, "scans kept in the local map", config::between(1, 1000));
    v.field("local_map_radius_m", local_map_radius_m, "local map radius", config::positive());
    v.field("local_map_voxel_m", local_map_voxel_m, "local map voxel", config::positive());
    v.field("normal_radius_m", normal_radius_m, "neighbourhood of a map normal", config::positive());
    v.field("map_update_distance_m", map_update_distance_m, "map insertion distance", config::nonNegative());
    v.field("map_update_angle_deg", map_update_angle_deg, "map insertion angle", config::nonNegative());
    v.field("use_wheel_prior", use_wheel_prior, "use wheel increments as the prior");
    v.field("recovery_overlap", recovery_overlap, "retry with a wide search below this overlap (0 = off)",
            config::between(0, 1));
    v.field("recovery_linear_window_m", recovery_linear_window_m, "recovery search +- x/y", config::positive());
    v.field("recovery_angular_window_deg", recovery_angular_window_deg, "recovery search +- yaw",
            config::positive());
    v.field("prior_check_deg", prior_check_deg,
            "wheel and constant-velocity priors differing by more yaw than this: match from both, keep the better "
            "(0 = wheel only)",
            config::nonNegative());
    v.field("gate_distance_m", gate_distance_m,
            "motion gating: a scan whose wheel motion since the last registered scan is below this (and "
            "gate_angle_deg) is not matched, it takes the wheel pose (0 = off)",
            config::nonNegative());
    v.field("gate_angle_deg", gate_angle_deg, "... and below this turn", config::nonNegative());
    v.field("gate_max_interval_s", gate_max_interval_s, "... unless this long has passed since the last registered scan",
            config::nonNegative());
  }
  void validate() const {
    if (max_threshold_m < min_threshold_m) throw config::InvalidParam("max_threshold_m", "must be >= min_threshold_m");
  }
};

enum class PredictionSource { None, Wheel, ConstantVelocity };

struct OdometryResult {
  common::Pose2 T_odom_base;            ///< registered (or predicted, when matching failed)
  common::Pose2 T_odom_base_predicted;  ///< the prior
  PredictionSource prediction = PredictionSource::None;
  MatchResult match;        ///< of this frame against the local map
  bool registered = false;  ///< the matcher succeeded and its pose was used
  bool map_updated = false;
  bool recovered = false;  ///< the correlative retry gave the pose
  bool gated = false;      ///< not matched, pose from the wheel ([odometry] gate_*)
  bool standing = false;   ///< gated, and the wheels have not moved since the last registered scan
  bool from_velocity_prior = false;  ///< the constant-velocity prior matched better than the wheel's
  double pairing_distance_m = 0.0;
};

class LidarOdometry {
 public:
  LidarOdometry(const OdometryParams& params, const MatcherParams& matcher);

  /// One scan (preprocessed points in the base frame) at stamp_s; `wheel_T_prev_curr`
  /// is the wheel-odometry increment since the previous scan, when available.
  OdometryResult registerFrame(const Points2& points_base, double stamp_s,
                               const std::optional<common::Pose2>& wheel_T_prev_curr = std::nullopt);
  /// What registerFrame will do with this scan: register it, or gate it (its
  /// points are then not used, the caller may pass none); `Standing` = gated and
  /// the wheels have not moved since the last registered scan (< 1 mm, < 0.06 deg).
  enum class Gate { Register, Gated, Standing };
  Gate gate(double stamp_s, const std::optional<common::Pose2>& wheel_T_prev_curr) const;

  const common::Pose2& pose() const { return T_odom_base_; }
  const LocalMap& localMap() const { return local_map_; }

 private:
  struct Prediction {
    common::Pose2 T_odom_base;
    PredictionSource source;
  };
  Prediction predict(double stamp_s, const std::optional<common::Pose2>& wheel_T_prev_curr) const;
  common::Pose2 constantVelocity(double stamp_s) const;
  void advance(const common::Pose2& T_new, double stamp_s);
  MatchResult registerScan(const Points2& points_base, const common::Pose2& prior, double pairing_m,
                           bool& recovered) const;

  OdometryParams params_;
  std::unique_ptr<ScanMatcher> matcher_;
  CorrelativeMatcher recovery_;
  AdaptiveThreshold threshold_;
  KeyframeSelector map_updates_;
  LocalMap local_map_;
  mutable std::unique_ptr<LikelihoodGrid> recovery_grid_;  ///< of the current local map near the prior, lazily
  mutable Eigen::Vector2d recovery_centre_ = Eigen::Vector2d::Zero();
  mutable double recovery_reach_m_ = 0.0;  ///< the grid holds every map point within this of recovery_centre_
  mutable int recovery_grid_age_ = 0;      ///< map insertions since the recovery grid was built
  common::Pose2 T_odom_base_;
  common::Pose2 last_delta_;  ///< previous frame-to-frame motion (constant-velocity model)
  double last_dt_s_ = 0.0;
  std::optional<double> last_stamp_s_;
  bool isSmall(const common::Pose2& wheel_motion) const;  ///< below gate_distance_m and gate_angle_deg
  common::Pose2 wheel_since_registered_;  ///< wheel motion since the last registered (not gated) scan
  bool previous_increment_small_ = false;  ///< the previous scan's wheel increment was below the gate
  double registered_stamp_s_ = 0.0;
};

}  // namespace slamnav::odometry
