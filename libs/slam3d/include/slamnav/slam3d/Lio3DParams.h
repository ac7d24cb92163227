// INI sections of the 3D lidar-inertial pipeline that belong to slam3d itself:
// [lio3d] (sensors and what to use), [wheel3d], [keyframes3d], [gnss3d], [loop3d].
// The front end's sections ([preprocess3d], [odometry3d], [matcher3d],
// [local_map3d]) and the IMU's ([imu], [imu_noise], [imu_static]) are loaded
// beside them by loadLio3DConfig.
#pragma once

#include <string>

#include "slamnav/config/Field.h"

namespace slamnav::slam3d {

struct Lio3DParams {
  std::string cloud_label;  ///< "" = the first 3D cloud label of the log
  std::string imu_label;    ///< "" = the first IMU label
  std::string gnss_label;   ///< "" = the first GNSS label
  std::string wheel_label;  ///< "" = the first wheel odometry label
  bool use_imu = true;      ///< deskew + prediction + IMU factors (false: constant velocity)
  bool imu_factors = true;  ///< preintegration factors between keyframes (velocity and bias variables)
  bool use_gnss = true;
  bool use_wheel_odometry = true;  ///< prediction along the lidar's degenerate directions + [wheel3d] factors
  bool loop_closure = true;
  double sweep_period_s = 0.1;  ///< sweep duration when points carry no time (azimuth model)
  double imu_tolerance_s = 0.05;  ///< seed 000 §2.1: the IMU must cover the sweep stamp within this
  double prior_rotation_scale = 1.0;  ///< scale of the IMU rotation prior's information (0: no prior)
  /// Translation of each sweep's prediction from the IMU (ImuVelocityFilter.h: preintegrated
  /// specific force + gravity, velocity corrected along the registration's measured directions);
  /// false: the front end's constant velocity (the IMU then gives only the rotation).
  bool imu_translation = true;
  double velocity_position_sigma_m = 0.02;  ///< registered position std in that filter (measured directions)
  double unmodelled_accel_density = 0.05;   ///< its process noise: unmodelled acceleration, m/s^2/sqrt(Hz)
  // Odometry edge information = ((scale H)^-1 + diag(sigma_t^2, sigma_r^2))^-1 (EdgeInformation.h):
  // the registration Hessian H keeps its shape (degenerate directions), the sigmas are the drift
  // per keyframe edge (simulator ground truth: 5-17 mm, 0.15-1 mrad).
  double odometry_information_scale = 1.0;   ///< scale of the registration Hessian on odometry edges
  double odometry_sigma_translation_m = 0.01;  ///< per-edge translation std added to the Hessian's
  double odometry_sigma_rotation_rad = 0.001;  ///< per-edge rotation std added to the Hessian's
  /// Along the registration's degenerate directions (a corridor's axis) the front end kept the
  /// prediction: the odometry edge gets this std there instead of the Hessian + floor (scaled
  /// tangent: metres, rotation at the sweep's RMS radius), so the IMU / wheel odometry carry them.
  double degenerate_sigma_m = 1.0;
  /// Register each sweep deskewed to its middle (odometry3d README "Deskew convention") or to its start.
  std::string register_at = "mid";
  /// Keyframe clouds kept for loops and maps: xyz only, voxel-downsampled to this (0 = as preprocessed).
  double keyframe_voxel_m = 0.0;
  /// The most recent keyframe clouds kept in memory; older ones go to an append-only temporary file
  /// ($TMPDIR, unlinked) and are read back for loop verification and the maps (0 = all in memory).
  int keyframe_clouds_in_memory = 30;
  double init_static_s = 1.0;   ///< IMU samples from the start used for static initialisation
  double map_voxel_m = 0.3;     ///< voxel of the written map.ply / map.pcd

  template <class V>
  void visit(V& v) {
    v.field("cloud_label", cloud_label, "sensor label of the sweeps (empty: first 3D cloud label)");
    v.field("imu_label", imu_label, "sensor label of the IMU (empty: first IMU label)");
    v.field("gnss_label", gnss_label, "sensor label of the GNSS receiver (empty: first GNSS label)");
    v.field("wheel_label", wheel_label, "sensor label of the wheel odometry (empty: first odometry label)");
    v.field("use_imu", use_imu, "deskew and predict with the IMU (false: constant velocity)");
    v.field("imu_factors", imu_factors, "IMU preintegration factors between keyframes");
    v.field("use_gnss", use_gnss, "GNSS position factors");
    v.field("use_wheel_odometry", use_wheel_odometry,
            "wheel odometry: prediction and [wheel3d] factors (when the log has it)");
    v.field("loop_closure", loop_closure, "search and add loop closures");
    v.field("sweep_period_s", sweep_period_s, "sweep duration for azimuth-timed points", config::positive());
    v.field("imu_tolerance_s", imu_tolerance_s, "IMU coverage needed around a sweep (seed: 50 ms)",
            config::positive());
    v.field("prior_rotation_scale", prior_rotation_scale, "weight of the IMU rotation prior (0 = none)",
            config::nonNegative());
    v.field("imu_translation", imu_translation,
            "translation of the sweep prediction from IMU preintegration with a velocity filter corrected along the "
            "registration's measured directions (false: constant velocity)");
    v.field("velocity_position_sigma_m", velocity_position_sigma_m,
            "std of a registered position in the IMU velocity filter (m)", config::positive());
    v.field("unmodelled_accel_density", unmodelled_accel_density,
            "IMU velocity filter process noise: unmodelled acceleration (bias, tilt, lever), m/s^2/sqrt(Hz)",
            config::positive());
    v.field("odometry_information_scale", odometry_information_scale,
            "scale of the registration Hessian on odometry edges", config::positive());
    v.field("odometry_sigma_translation_m", odometry_sigma_translation_m,
            "std of an odometry edge's translation (per axis) on top of the registration's", config::positive());
    v.field("odometry_sigma_rotation_rad", odometry_sigma_rotation_rad,
            "std of an odometry edge's rotation (per axis) on top of the registration's", config::positive());
    v.field("degenerate_sigma_m", degenerate_sigma_m,
            "std of an odometry edge along the registration's degenerate directions (m; rotation at the RMS radius)",
            config::positive());
    v.field("register_at", register_at, "deskew and register each sweep at its middle or its start",
            config::Choices{{"mid", "start"}});
    v.field("keyframe_voxel_m", keyframe_voxel_m,
            "voxel of the kept keyframe clouds (xyz only; 0 = as preprocessed)", config::nonNegative());
    v.field("keyframe_clouds_in_memory", keyframe_clouds_in_memory,
            "most recent keyframe clouds kept in memory, older ones in a temporary file read back for loops and maps "
            "(0 = all in memory)",
            config::between(0, 1000000));
    v.field("init_static_s", init_static_s, "IMU window for static initialisation", config::positive());
    v.field("map_voxel_m", map_voxel_m, "voxel of the written point map", config::positive());
  }
  void validate() const {}
};

/// [wheel3d]: how the wheel odometry (planar x, y, yaw of the base) enters when [lio3d]
/// use_wheel_odometry is on and the log has it.
struct Wheel3DParams {
  /// Translation of each sweep's prediction from the wheels (rotation from the gyro / constant
  /// velocity): along a degenerate direction the front end keeps the prediction. With the IMU
  /// velocity filter running ([lio3d] imu_translation) the wheel increment is a planar position
  /// measurement in it (std as the factors' below), fused with the IMU's dead reckoning.
  bool prediction = true;
  /// Planar translation factors between keyframes: never, only on edges whose lidar registration
  /// was degenerate, or on every edge (the wheels' scale error then biases the whole map).
  std::string factors = "degenerate";
  double sigma_distance_fraction = 0.02;  ///< forward std per metre travelled
  double sigma_lateral_fraction = 0.02;   ///< sideways std per metre travelled
  double sigma_min_m = 0.005;             ///< per-edge std floor
  double max_gap_s = 0.2;                 ///< longer gaps between readings: no increment across them

  template <class V>
  void visit(V& v) {
    v.field("prediction", prediction, "translation of the sweep prediction from the wheels");
    v.field("factors", factors, "planar wheel factors between keyframes",
            config::Choices{{"off", "degenerate", "always"}});
    v.field("sigma_distance_fraction", sigma_distance_fraction, "forward std per metre travelled",
            config::positive());
    v.field("sigma_lateral_fraction", sigma_lateral_fraction, "sideways std per metre travelled",
            config::positive());
    v.field("sigma_min_m", sigma_min_m, "per-edge std floor", config::positive());
    v.field("max_gap_s", max_gap_s, "no increment across a longer gap between readings", config::positive());
  }
  void validate() const {}
};

struct Keyframe3DParams {
  double distance_m = 1.0;   ///< new keyframe after this translation ...
  double angle_deg = 10.0;   ///< ... or this rotation
  double max_interval_s = 5.0;  ///< ... or this long
  // Speed-adaptive distance (seed 000): distance = clamp(speed * adaptive_time_s, distance_m, adaptive_max_m).
  bool speed_adaptive = true;
  double adaptive_time_s = 0.3;
  double adaptive_max_m = 3.0;

  template <class V>
  void visit(V& v) {
    v.field("distance_m", distance_m, "translation for a new keyframe", config::positive());
    v.field("angle_deg", angle_deg, "rotation for a new keyframe", config::positive());
    v.field("max_interval_s", max_interval_s, "longest time between keyframes", config::positive());
    v.field("speed_adaptive", speed_adaptive, "grow the distance with speed");
    v.field("adaptive_time_s", adaptive_time_s, "adaptive distance = speed * this", config::positive());
    v.field("adaptive_max_m", adaptive_max_m, "largest adaptive distance", config::positive());
  }
  void validate() const {
    if (adaptive_max_m < distance_m) throw config::InvalidParam("adaptive_max_m", "must be >= distance_m");
  }
};

/// The lever arm is the GNSS observation's sensor pose (override: [sensor.LABEL] in the ingestion sections).
struct Gnss3DParams {
  int min_fix_quality = 1;          ///< NMEA quality below: ignored
  double sigma_horizontal_m = 1.0;  ///< per fix, scaled by HDOP when given
  double sigma_vertical_m = 2.0;    ///< RMC fixes (no altitude) get 1000x this
  bool use_hdop = true;
  double align_min_distance_m = 10.0;  ///< path length before the ENU -> map yaw is estimated
  double align_min_fixes = 10;
  double gate_chi2 = 11.34;          ///< Mahalanobis gate (3 dof, 99 %) against the predicted position
  double min_interval_s = 0.5;       ///< at most one factor per keyframe and per this long
  std::string kernel = "huber";
  double kernel_width = 2.0;

  template <class V>
  void visit(V& v) {
    v.field("min_fix_quality", min_fix_quality, "NMEA fix quality needed", config::between(0, 9));
    v.field("sigma_horizontal_m", sigma_horizontal_m, "horizontal std of a fix", config::positive());
    v.field("sigma_vertical_m", sigma_vertical_m, "vertical std of a fix", config::positive());
    v.field("use_hdop", use_hdop, "scale sigma_horizontal_m by HDOP");
    v.field("align_min_distance_m", align_min_distance_m, "travel before aligning ENU to the map",
            config::positive());
    v.field("align_min_fixes", align_min_fixes, "fixes before aligning ENU to the map", config::atLeast(3));
    v.field("gate_chi2", gate_chi2, "Mahalanobis gate of a fix", config::positive());
    v.field("min_interval_s", min_interval_s, "shortest time between two GNSS factors", config::nonNegative());
    v.field("kernel", kernel, "robust kernel of GNSS factors", config::Choices{{"none", "huber", "cauchy", "dcs"}});
    v.field("kernel_width", kernel_width, "robust kernel width", config::positive());
  }
  void validate() const {}
};

struct Loop3DParams {
  double search_radius_m = 10.0;     ///< candidates within this (plus 3 sigma of the marginal)
  double min_separation_s = 30.0;    ///< a candidate is this much older than the query
  int every_keyframes = 2;           ///< search from every n-th keyframe
  int submap_keyframes = 10;         ///< keyframes either side of the candidate in its submap
  /// The last candidate submap (its target) is reused while the new candidate lies within this many
  /// keyframes of its centre; the loop edge then ties the query to that centre (0 = rebuild every time).
  int submap_reuse_keyframes = 5;
  /// The query keyframe cloud is voxel-downsampled to this for verification (0 = as kept).
  double query_voxel_m = 1.0;
  double max_fitness_m = 0.3;        ///< accept: RMS inlier distance below
  double min_overlap = 0.4;          ///< accept: fraction of points with a neighbour
  double max_correction_m = 15.0;    ///< accept: the loop moves the query less than this
  double information_scale = 1.0;    ///< scale of the loop match Hessian
  double sigma_translation_m = 0.05;  ///< loop edge translation std on top of the match's
  double sigma_rotation_rad = 0.002;  ///< loop edge rotation std on top of the match's
  // Huber, not DCS: a correct first closure after a long loop has a residual of many loop sigmas
  // (the drift), which DCS scales to nothing (tests/unit/slam3d/test_edge_information.cpp);
  // the loops are verified geometrically (fitness, overlap, correction) before they get here.
  std::string kernel = "huber";
  double kernel_width = 2.0;

  template <class V>
  void visit(V& v) {
    v.field("search_radius_m", search_radius_m, "candidate distance", config::positive());
    v.field("min_separation_s", min_separation_s, "candidate must be this much older", config::positive());
    v.field("every_keyframes", every_keyframes, "search from every n-th keyframe", config::atLeast(1));
    v.field("submap_keyframes", submap_keyframes, "keyframes either side in a candidate submap",
            config::between(0, 100));
    v.field("submap_reuse_keyframes", submap_reuse_keyframes,
            "reuse the last candidate submap while the candidate is within this many keyframes of its centre "
            "(0 = rebuild every time)",
            config::between(0, 100));
    v.field("query_voxel_m", query_voxel_m, "voxel of the query keyframe cloud in verification (0 = as kept)",
            config::nonNegative());
    v.field("max_fitness_m", max_fitness_m, "accept below this RMS inlier distance", config::positive());
    v.field("min_overlap", min_overlap, "accept above this overlap", config::between(0, 1));
    v.field("max_correction_m", max_correction_m, "reject loops that move the query more", config::positive());
    v.field("information_scale", information_scale, "scale of the loop match Hessian on loop edges",
            config::positive());
    v.field("sigma_translation_m", sigma_translation_m, "std of a loop edge's translation on top of the match's",
            config::positive());
    v.field("sigma_rotation_rad", sigma_rotation_rad, "std of a loop edge's rotation on top of the match's",
            config::positive());
    v.field("kernel", kernel, "robust kernel of loop factors", config::Choices{{"none", "huber", "cauchy", "dcs"}});
    v.field("kernel_width", kernel_width, "robust kernel width", config::positive());
  }
  void validate() const {}
};

}  // namespace slamnav::slam3d
