// The 3D lidar-inertial SLAM core (LIO-SAM shape), fed in time order:
//   IMU samples (base frame) -> static initialisation (gyro bias, gravity
//   direction), rotation prediction, deskew motion, preintegration;
//   sweeps (base frame, per-point time) -> deskew -> preprocess ->
//   scan-to-local-map registration with the IMU prior (odometry3d) ->
//   keyframes -> SE(3) graph with odometry, IMU, GNSS and verified loops;
//   GNSS fixes (local ENU) -> aligned to the map, gated, factors.
// Pure: no MRPT, no files. finish() solves in batch; trajectory() then has a
// pose for every sweep.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "slamnav/imu/StaticInitializer.h"
#include "slamnav/odometry3d/Cloud3.h"
#include "slamnav/odometry3d/Deskew.h"
#include "slamnav/odometry3d/LidarOdometry3D.h"
#include "slamnav/slam3d/ImuBuffer.h"
#include "slamnav/slam3d/ImuVelocityFilter.h"
#include "slamnav/slam3d/KeyframeCloudStore.h"
#include "slamnav/slam3d/KeyframeGraph3D.h"
#include "slamnav/slam3d/KeyframeSelector3D.h"
#include "slamnav/slam3d/Lio3DConfig.h"
#include "slamnav/slam3d/WheelOdometryBuffer.h"

namespace slamnav::slam3d {

/// CPU seconds of the processing thread per stage of the per-sweep step, summed over the run.
struct Lio3DStageTimes {
  double deskew = 0, preprocess = 0, registration = 0;  ///< registration: odometry3d update incl. local-map insertion
  double keyframe = 0;                                  ///< keyframe bookkeeping, graph factors, incremental solve, GNSS
  double loop_search = 0, loop_submap = 0, loop_align = 0, loop_solve = 0;  ///< candidates, target build, match, solve
  double other = 0;                                     ///< the rest of the sweep (degeneracy, velocity, trajectory)
};

struct Lio3DStats {
  std::size_t sweeps = 0, keyframes = 0, registration_failures = 0, degenerate = 0;
  std::size_t imu_deskewed = 0, imu_predicted = 0, imu_fallback = 0;  ///< sweeps with/without IMU coverage
  std::size_t imu_translation_predicted = 0;  ///< sweeps whose predicted translation came from the IMU velocity filter
  std::size_t wheel_readings = 0, wheel_predicted = 0, wheel_factors = 0, degenerate_edges = 0;
  std::size_t keyframe_cloud_points = 0;  ///< kept for loops and maps (xyz floats)
  std::size_t gnss_fixes = 0, gnss_factors = 0, gnss_gated = 0;
  bool gnss_aligned = false;
  std::size_t loop_candidates = 0, loops_accepted = 0, loops_rejected = 0;
  std::size_t max_local_map_points = 0;
  std::string static_init = "not run";  ///< StaticInitStatus name, or "no imu"
  double sweep_seconds_sum = 0, sweep_seconds_max = 0;  ///< wall time
  double sweep_cpu_seconds_sum = 0;  ///< CPU time of the processing thread (what a loaded machine does not inflate)
  Lio3DStageTimes stage_cpu_s;       ///< the same CPU time split by stage
  std::size_t loop_searches = 0;     ///< keyframes that looked for a loop (gated ones excluded)
  /// Per-sweep CPU time histogram, 0.5 ms bins (the last one: everything above 2 s): bounded memory.
  std::vector<std::uint32_t> sweep_ms_histogram = std::vector<std::uint32_t>(4001, 0);
  double sweepSecondsQuantile(double q) const;
  double final_chi2 = 0;
  std::string final_termination;
  std::vector<std::string> warnings;  ///< first ones (IMU problems, init)
  std::map<std::string, std::size_t> terminations;  ///< registration terminations, counted
};

struct SweepResult {
  Eigen::Isometry3d T_map_base = Eigen::Isometry3d::Identity();
  bool registered = false;
  bool keyframe = false;
  std::size_t local_map_points = 0;
  double seconds = 0;      ///< wall
  double cpu_seconds = 0;  ///< CPU of this thread
};

/// The registration's degeneracy of one sweep (Registration3DResult): how many directions were
/// unconstrained, the eigenvalue ratio and the weakest direction (scaled tangent: translation m,
/// rotation x RMS radius; the registration's basis when degenerate, else the smallest eigenvector).
struct SweepDegeneracy {
  double stamp_s = 0;
  bool registered = false;
  int dims = 0;
  double eigen_ratio = 0;  ///< smallest / largest eigenvalue of the scaled registration information
  Eigen::Matrix<double, 6, 1> weakest = Eigen::Matrix<double, 6, 1>::Zero();
};

struct LoopRecord {
  std::size_t query = 0, candidate = 0;
  double distance_m = 0, fitness_m = 0, overlap = 0, correction_m = 0;
  bool accepted = false;
  std::string reason;
};

class Lio3D {
 public:
  explicit Lio3D(const Lio3DConfig& cfg);
  ~Lio3D();

  /// A sample rotated into base axes, measured at `lever_base` (the IMU's position in the base
  /// frame, from its sensor pose). Problems (dropped samples, gaps) are counted and returned.
  std::optional<std::string> addImu(const imu::ImuSample& s, const Eigen::Vector3d& lever_base = Eigen::Vector3d::Zero());
  /// A GNSS fix in local ENU with its per-axis standard deviations and the
  /// antenna's position in the base frame (lever arm).
  void addGnss(double stamp_s, const Eigen::Vector3d& enu, const Eigen::Vector3d& sigma_m,
               const Eigen::Vector3d& lever_base);
  /// A sweep in the base frame; time_s relative to stamp_s (empty: no deskew). It is processed
  /// once the IMU has covered it (or the next sweep came, or at finish()).
  void addSweep(const odometry3d::Cloud3& sweep_in_base);
  /// A wheel odometry reading: the planar pose of the base in the odometry's frame.
  void addWheelOdometry(double stamp_s, const common::Pose2& odometry);
  void finish();

  struct TrajectoryPose {
    double stamp_s;
    Eigen::Isometry3d T_map_base;
  };
  /// One pose per sweep from the current (after finish(): final) keyframe poses.
  std::vector<TrajectoryPose> trajectory() const;
  std::vector<TrajectoryPose> keyframePoses() const;
  /// Keyframe clouds (base frame, preprocessed, xyz) for maps: older ones read back from the spill file.
  const KeyframeCloudStore& keyframeClouds() const { return kf_clouds_; }
  const KeyframeGraph3D& graph() const { return *graph_; }
  const Lio3DStats& stats() const { return stats_; }
  const std::vector<LoopRecord>& loops() const { return loop_records_; }
  /// One entry per processed sweep.
  const std::vector<SweepDegeneracy>& degeneracy() const { return degeneracy_; }
  /// Points in the front end's local map now.
  std::size_t localMapPoints() const { return odo_.localMapSize(); }

 private:
  void initialize(double stamp_s);
  void drain(bool all);
  SweepResult processSweep(const odometry3d::Cloud3& sweep);
  odometry3d::SweepMotion sweepMotion(const odometry3d::Cloud3& c);
  Matrix6d odometryInformation(const Matrix6d& info, const Eigen::Matrix3d& R_prev_this) const;
  void addKeyframe(const odometry3d::Cloud3& cloud, const Eigen::Isometry3d& T_odom_base, double stamp_s);
  void processGnss();
  void searchLoop(std::size_t k);
  void warn(const std::string& w);

  Lio3DConfig cfg_;
  std::deque<odometry3d::Cloud3> pending_;  ///< sweeps waiting for the IMU to cover them
  odometry3d::LidarOdometry3D odo_;
  std::unique_ptr<odometry3d::Registration3D> loop_matcher_;
  KeyframeSelector3D selector_;
  std::unique_ptr<KeyframeGraph3D> graph_;
  ImuBuffer imu_;
  bool initialized_ = false;
  imu::ImuBias bias_;
  Eigen::Isometry3d T_map_odom0_ = Eigen::Isometry3d::Identity();  ///< gravity alignment of the first pose
  std::optional<double> prev_stamp_s_;
  Eigen::Isometry3d prev_T_odom_base_ = Eigen::Isometry3d::Identity();
  Eigen::Vector3d v_odom_ = Eigen::Vector3d::Zero();  ///< velocity of the base in odom
  Eigen::Vector3d w_base_ = Eigen::Vector3d::Zero();  ///< angular rate in base
  ImuVelocityFilter velocity_;  ///< IMU point position / velocity in odom (after a static start)
  Eigen::Matrix3d R_odom_map_ = Eigen::Matrix3d::Identity();  ///< gravity direction for it: static start, then the graph's
  std::deque<std::pair<double, Eigen::Isometry3d>> history_;  ///< recent (stamp, T_odom_base) for the velocity
  Matrix6d last_information_ = Matrix6d::Identity() * 1e4;  ///< of the last registered sweep
  // The most degenerate registration since the last keyframe (its edge gets those directions free).
  int edge_degenerate_dims_ = 0;
  Matrix6d edge_degenerate_basis_ = Matrix6d::Zero();
  double edge_rms_radius_m_ = 1.0;
  std::vector<SweepDegeneracy> degeneracy_;
  WheelOdometryBuffer wheel_;
  // Keyframes
  KeyframeCloudStore kf_clouds_;
  // The last loop candidate submap (in its centre keyframe's frame), reused for nearby candidates.
  std::optional<odometry3d::Target3D> loop_submap_;
  std::size_t loop_submap_centre_ = 0;
  std::vector<Eigen::Isometry3d> kf_T_odom_;
  struct SweepRef {
    double stamp_s;
    std::size_t kf;
    Eigen::Isometry3d T_kf_base;
  };
  std::vector<SweepRef> sweeps_;
  std::vector<std::pair<double, Eigen::Isometry3d>> before_first_kf_;  ///< (stamp, T_odom_base) before init
  std::optional<double> first_sweep_s_;
  // GNSS
  struct Fix {
    double stamp_s;
    Eigen::Vector3d enu, sigma;
  };
  std::deque<Fix> fixes_;
  std::deque<std::size_t> gnss_pending_;  ///< keyframes waiting for a fix after their stamp
  std::vector<std::pair<std::size_t, Fix>> gnss_unaligned_;  ///< (keyframe, interpolated fix) before alignment
  std::optional<Eigen::Isometry3d> T_map_enu_;
  Eigen::Vector3d lever_ = Eigen::Vector3d::Zero();  ///< GNSS antenna in base
  Eigen::Vector3d imu_lever_ = Eigen::Vector3d::Zero();  ///< IMU in base
  double last_gnss_factor_s_ = -1e18;
  std::vector<LoopRecord> loop_records_;
  std::size_t last_loop_kf_ = 0;
  Lio3DStats stats_;
};

}  // namespace slamnav::slam3d
