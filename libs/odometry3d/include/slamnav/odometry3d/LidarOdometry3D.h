// 3D lidar odometry: scan-to-local-map registration in the odom frame (KISS-ICP
// shape): predict (the caller's IMU/wheel prediction, or constant velocity),
// register with an adaptive pairing distance and the prediction's information as
// prior, keep the prior along degenerate directions, update the bounded map.
// INI section [odometry3d]; the matcher and the map come from [matcher3d] and
// [local_map3d]:
//   LidarOdometry3DParams p = loader.load<LidarOdometry3DParams>("odometry3d", {});
//   p.matcher = loader.load<Matcher3DParams>("matcher3d", {});
//   p.local_map = loader.load<LocalMap3DParams>("local_map3d", {});
//   LidarOdometry3D odo(p);
//   Cloud3 c = preprocess(deskew(sweep_in_base, motion), pre);
//   Registration3DResult r = odo.update(c, T_odom_base_predicted, prior_information);
//   // r.T_target_source = T_odom_base; r.information (base-frame tangent) sizes the edge.
#pragma once

#include <optional>
#include <string>

#include "slamnav/odometry3d/GuessSearch3D.h"
#include "slamnav/odometry3d/LocalMap3D.h"
#include "slamnav/odometry3d/Registration3D.h"

namespace slamnav::odometry3d {

struct LidarOdometry3DParams {
  Matcher3DParams matcher;     ///< [matcher3d], not visited here
  LocalMap3DParams local_map;  ///< [local_map3d], not visited here
  GuessSearch3DParams guess_search;  ///< the guess_* keys below (default: off)
  // Adaptive pairing distance (KISS-ICP, Vizzo et al. RA-L 2023, eq. 4): 3 sigma of
  // the recent prediction errors, from initial_threshold_m until enough motion.
  // Pairing beyond [local_map3d] voxel_m is not searched (27 voxels at most).
  double initial_threshold_m = 1.0;
  double min_threshold_m = 0.3;
  double max_threshold_m = 1.0;
  double threshold_range_m = 50.0;  ///< lever arm of rotation errors (max range of the sweep)
  double min_motion_m = 0.1;        ///< smaller motions do not adapt the threshold
  /// Also add sweeps that failed to register, at the prediction (KISS-ICP always inserts):
  /// without it one failure starves the map and every later sweep fails too.
  bool insert_unregistered = true;
  /// When the wide-basin guess search (guess_search, off unless its windows are > 0) runs:
  /// "always", or "after_trouble": only after a sweep that was flagged degenerate, failed, or
  /// stopped at max_iterations (the prediction of the next one is then the suspect).
  std::string guess_search_when = "always";

  template <class V>
  void visit(V& v) {
    v.field("initial_threshold_m", initial_threshold_m, "first pairing distance", config::positive());
    v.field("min_threshold_m", min_threshold_m, "pairing distance floor", config::positive());
    v.field("max_threshold_m", max_threshold_m, "pairing distance ceiling", config::positive());
    v.field("threshold_range_m", threshold_range_m, "rotation lever arm of the threshold", config::positive());
    v.field("min_motion_m", min_motion_m, "smaller motions do not adapt the threshold", config::nonNegative());
    v.field("insert_unregistered", insert_unregistered, "add failed sweeps to the map at the prediction");
    v.field("guess_search_when", guess_search_when, "always | after_trouble (degenerate, failed or max_iterations)",
            config::Choices{{"always", "after_trouble"}});
    v.field("guess_yaw_window_deg", guess_search.yaw_window_deg, "guess search: yaw half-width (0 = off)",
            config::nonNegative());
    v.field("guess_yaw_step_deg", guess_search.yaw_step_deg, "guess search: yaw step", config::positive());
    v.field("guess_translation_window_m", guess_search.translation_window_m,
            "guess search: x / y half-width (0 = off)", config::nonNegative());
    v.field("guess_translation_step_m", guess_search.translation_step_m, "guess search: x / y step",
            config::positive());
    v.field("guess_score_distance_m", guess_search.score_distance_m, "guess search: distance of a scoring point",
            config::positive());
    v.field("guess_min_height_m", guess_search.min_height_m, "guess search: height of a used point above the low points",
            config::nonNegative());
    v.field("guess_max_points", guess_search.max_points, "guess search: points scored per hypothesis",
            config::between(10, 100000));
    v.field("guess_min_gain", guess_search.min_gain, "guess search: score ratio over the guess to move it",
            config::atLeast(1.0));
  }
  void validate() const {
    if (max_threshold_m < min_threshold_m) throw config::InvalidParam("max_threshold_m", "must be >= min_threshold_m");
    matcher.validate();
    local_map.validate();
    guess_search.validate();
  }
};

class LidarOdometry3D {
 public:
  explicit LidarOdometry3D(const LidarOdometry3DParams& p);

  /// cloud: deskewed + preprocessed, base frame at cloud.stamp_s; the predicted
  /// pose (IMU/odometry) and its information (zero = no prior). Returns the
  /// result with T_target_source = the T_odom_base estimate (the prediction when
  /// the registration failed, converged = false).
  Registration3DResult update(const Cloud3& cloud, const Eigen::Isometry3d& T_odom_base_predicted,
                              const Matrix6d& prior_information);
  /// Constant-velocity prediction for a sweep at stamp_s (the previous motion
  /// rescaled to the interval); identity before the first sweep.
  Eigen::Isometry3d predictConstantVelocity(double stamp_s) const;

  std::size_t localMapSize() const { return map_.size(); }
  const LocalMap3D& localMap() const { return map_; }
  const Eigen::Isometry3d& pose() const { return T_odom_base_; }
  double pairingDistance() const;
  /// The wide-basin search of the last update (guess_search).
  const GuessSearch3DResult& lastGuessSearch() const { return last_search_; }

 private:
  void adaptThreshold(const Eigen::Isometry3d& predicted, const Eigen::Isometry3d& estimated);

  LidarOdometry3DParams p_;
  std::unique_ptr<Registration3D> matcher_;
  LocalMap3D map_;
  Eigen::Isometry3d T_odom_base_ = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d last_delta_ = Eigen::Isometry3d::Identity();
  double last_dt_s_ = 0;
  std::optional<double> last_stamp_s_;
  double error_sum2_ = 0;  ///< adaptive threshold statistics
  int error_count_ = 0;
  GuessSearch3DResult last_search_;
  bool last_trouble_ = false;  ///< the last sweep was degenerate / failed / at max_iterations
};

}  // namespace slamnav::odometry3d
