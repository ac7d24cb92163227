// The 2D lidar SLAM pipeline: scan-to-local-map odometry, keyframes, verified
// loop closures in a robust pose graph, and a pose for every scan. Pure: scans
// in, poses and logs out; the app does the reading and writing.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "slamnav/odometry/LidarOdometry.h"
#include "slamnav/slam/KeyframeGraph2D.h"
#include "slamnav/slam/Slam2DConfig.h"
#include "slamnav/slam/SubmapCache.h"
#include "slamnav/slam/TrajectoryAssembler.h"

namespace slamnav::slam {

struct LoopRecord {
  std::size_t current = 0, candidate = 0;  ///< keyframe indices
  double stamp_s = 0;                      ///< of the current keyframe
  double distance_m = 0, gate_m = 0;
  LoopDecision decision;
  double final_weight = -1;  ///< robust-kernel weight after the final solve (-1: not in graph)
  double final_chi2 = -1;    ///< plain χ² of its edge after the final solve (-1: not in graph)
  std::size_t graph_loop = static_cast<std::size_t>(-1);  ///< loop id in the graph, when accepted
};

/// Per scan: how the odometry registered it (odometry.csv).
struct ScanRecord {
  double stamp_s = 0;
  bool registered = false, keyframe = false, recovered = false;
  bool gated = false;     ///< not matched, wheel pose ([odometry] gate_*)
  bool standing = false;  ///< gated with no wheel motion since the last registered scan: follows it
  int degenerate_dims = 0;
  double overlap = 0, fitness_m = 0;
  Eigen::Vector3d localizability = Eigen::Vector3d::Zero();  ///< weak axis, strong axis, rotation
  Eigen::Vector2d weak_axis_odom = Eigen::Vector2d::Zero();  ///< weakest translation axis, odom frame
  common::Pose2 T_odom_base, wheel_increment;                ///< registered pose; wheel increment (0 if none)
};

struct ScanOutcome {
  bool keyframe = false;
  bool registered = false;
  std::size_t loops_accepted = 0;
};

struct Slam2DStats {
  std::size_t scans = 0, keyframes = 0, registration_failures = 0;
  std::size_t scans_gated = 0;  ///< scans not matched ([odometry] gate_*)
  std::size_t loop_candidates = 0, loops_accepted = 0, loops_rejected = 0, optimizations = 0;
  std::size_t loops_removed = 0;  ///< accepted, then removed by the graph consistency check (counted as rejected)
  std::size_t scans_refined = 0;
  double final_chi2 = 0;
  std::string final_termination;
};

class Slam2D {
 public:
  explicit Slam2D(const Slam2DConfig& config);

  /// One scan; `wheel_T_odom_base` is the wheel-odometry pose at the scan stamp, when known.
  ScanOutcome addScan(const odometry::PolarScan& scan, const std::optional<common::Pose2>& wheel_T_odom_base);
  /// Final batch solve over every keyframe and loop.
  void finish();

  std::vector<StampedPose2> trajectory() const;  ///< every scan, map frame (refined after finish())
  std::vector<StampedPose2> keyframes() const;
  const std::vector<LoopRecord>& loops() const { return loops_; }
  const std::vector<ScanRecord>& scanRecords() const { return scan_records_; }
  const KeyframeGraph2D& graph() const { return graph_; }
  /// Add a loop edge that did not come from verification (tests: a wrong loop must not break the map).
  void injectLoop(std::size_t from_kf, std::size_t to_kf, const common::Pose2& T_from_to,
                  const Eigen::Matrix3d& information, const std::string& reason);
  const std::vector<odometry::Points2>& keyframePoints() const { return kf_points_; }
  const Slam2DStats& stats() const { return stats_; }

 private:
  void addKeyframe(const common::Pose2& T_odom_base, const odometry::Points2& points, double stamp_s);
  std::size_t closeLoops(std::size_t k, double stamp_s);
  void solve();
  /// Remove loops the solved graph disagrees with ([graph] loop_max_chi2), re-solving from `before`.
  std::size_t enforceLoopConsistency(const std::vector<common::Pose2>& before, const backend::OptimizerParams* batch);

  Slam2DConfig config_;
  odometry::LidarOdometry odometry_;
  odometry::KeyframeSelector keyframe_selector_;
  std::unique_ptr<odometry::ScanMatcher> loop_matcher_;
  std::unique_ptr<odometry::CorrelativeMatcher> wide_matcher_;
  std::unique_ptr<odometry::ScanMatcher> refine_matcher_;  ///< the loop matcher, with [refinement]'s degeneracy test
  KeyframeGraph2D graph_;
  TrajectoryAssembler assembler_;
  SubmapCache submaps_;
  std::vector<odometry::Points2> kf_points_;
  std::vector<double> kf_path_m_, kf_stamps_;
  std::vector<LoopRecord> loops_;
  std::vector<std::size_t> record_of_loop_;  ///< graph loop id -> index in loops_
  std::vector<ScanRecord> scan_records_;
  std::vector<odometry::Points2> scan_points_;  ///< every scan, for the final refinement
  std::vector<std::size_t> scan_keyframe_;      ///< keyframe whose submap refines each scan
  std::vector<char> scan_is_keyframe_;          ///< keyframe scans keep their graph pose (2: standing, follows its reference)
  std::vector<std::size_t> scan_reference_;     ///< standing scans: the last registered scan before them (else itself)
  std::vector<StampedPose2> refined_;           ///< set by finish() when refinement is on
  std::optional<common::Pose2> last_wheel_, last_pose_;
  double last_stamp_s_ = 0, path_m_ = 0;
  std::size_t pending_loops_ = 0;
  std::optional<Eigen::Matrix2d> current_cov_;  ///< of the latest keyframe, refreshed every few keyframes
  Slam2DStats stats_;
};

}  // namespace slamnav::slam
