// The SLAM pose graph of 2D keyframes over our back end: one SE(2) node per
// keyframe, odometry edges between consecutive keyframes, verified loop edges
// under a robust kernel. The first keyframe anchors the gauge.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "slamnav/backend/IncrementalOptimizer.h"
#include "slamnav/backend/Optimizer.h"
#include "slamnav/backend/PoseGraph.h"
#include "slamnav/common/Pose2.h"
#include "slamnav/slam/LoopConsistency.h"

namespace slamnav::slam {

/// Section [graph].
struct GraphParams {
  double odom_sigma_xy_m = 0.05;          ///< per keyframe edge, plus ...
  double odom_sigma_xy_per_m = 0.02;      ///< ... this much per metre travelled
  /// The scan-to-map front end turns far more precisely than 1 deg per keyframe;
  /// looser yaw let loop closures bend whole corridors (ACES, Seattle: ATE -8..-12 %).
  double odom_sigma_yaw_deg = 0.1;
  double odom_sigma_yaw_per_m_deg = 0.2;
  std::string odom_kernel = "none";
  double odom_kernel_width = 3.0;
  std::string loop_kernel = "huber";        ///< robust kernel of loop-closure edges
  double loop_kernel_width = 1.0;
  double loop_information_scale = 0.003;  ///< matcher information is optimistic (correlated beams)
  std::uint32_t optimize_every_loops = 1; ///< solve after this many new loop edges
  /// Global loop consistency: after a solve, a loop edge whose plain χ² (rᵀΩr, no kernel) at the
  /// solved estimate exceeds this is one the rest of the graph disagrees with; the worst such loop is
  /// removed and the graph re-solved without it (0 = off).
  double loop_max_chi2 = 10;
  std::uint32_t loop_max_removals_per_solve = 3;  ///< bound on remove + re-solve rounds per solve
  /// ... and only when the loops between keyframes this close to its ends (its neighbours) do not
  /// agree with it more often than not (pairwise cycle χ² ≤ loop_max_chi2; LoopConsistency.h).
  std::uint32_t loop_consistency_window_kf = 10;

  template <class V>
  void visit(V& v);
  void validate() const;
};

class KeyframeGraph2D {
 public:
  explicit KeyframeGraph2D(const GraphParams& params);

  /// Add keyframe `T_map_kf` (initial guess); returns its index.
  std::size_t addKeyframe(const common::Pose2& T_map_kf);
  /// Odometry edge between consecutive keyframes, sized by the travelled distance.
  void addOdometry(std::size_t from, std::size_t to, const common::Pose2& T_from_to);
  /// Loop edge with the matcher's information (scaled by loop_information_scale); returns its loop id
  /// (0, 1, ... in the order added; stays valid after removals).
  std::size_t addLoop(std::size_t from, std::size_t to, const common::Pose2& T_from_to,
               const Eigen::Matrix3d& information);

  /// Incremental update (odometry leaves placed by composition, loops solved by
  /// re-linearising what moved); returns how many keyframes moved.
  std::size_t update();
  /// Batch solve from the current estimate; keeps the result as the new estimate.
  backend::OptimizeResult optimize(const backend::OptimizerParams& params);
  /// Drop loop `id` and rebuild the optimiser without it, starting from `T_map_kf` (one pose per
  /// keyframe, e.g. the estimate before the solve that took the loop in); then re-solve
  /// incrementally (`batch` = nullptr) or in batch with those parameters.
  void removeLoop(std::size_t id, const std::vector<common::Pose2>& T_map_kf,
                  const backend::OptimizerParams* batch = nullptr);
  /// Plain χ² (rᵀΩr) of loop `id` at the current estimate; -1 when removed.
  double loopChi2(std::size_t id) const;
  bool loopActive(std::size_t id) const { return edges_.at(loop_edges_.at(id)).active; }
  std::size_t loopsAdded() const { return loop_edges_.size(); }
  /// Loop `id` as in the graph (information scaled by loop_information_scale and floored).
  LoopEdge2 loopEdge(std::size_t id) const;

  /// Marginal covariance of keyframe k's position (relative to the first keyframe).
  std::optional<Eigen::Matrix2d> positionCovariance(std::size_t k);

  std::size_t size() const { return poses_.size(); }
  std::size_t loopCount() const;  ///< loops in the graph (added minus removed)
  const common::Pose2& pose(std::size_t k) const { return poses_.at(k); }
  const std::vector<common::Pose2>& poses() const { return poses_; }
  /// Per loop id: the IRLS weight of its kernel at the current estimate (1 = fully trusted; -1 removed).
  std::vector<double> loopWeights() const;
  const backend::PoseGraph& graph() const { return batch_ ? *batch_ : inc_->graph(); }

 private:
  void refreshPoses(const backend::PoseGraph& g);
  void addEdgeFactor(std::size_t edge);

  struct Edge {  ///< every edge as added, so the optimiser can be rebuilt without a removed loop
    std::size_t from = 0, to = 0;
    Eigen::Vector3d z = Eigen::Vector3d::Zero();
    Eigen::Matrix3d info = Eigen::Matrix3d::Identity();
    bool loop = false, active = true;
    std::size_t factor = 0;  ///< index in the optimiser's graph while active
  };

  GraphParams params_;
  std::unique_ptr<backend::IncrementalOptimizer> inc_;
  std::unique_ptr<backend::PoseGraph> batch_;  ///< the graph after a batch solve (until the next change)
  std::vector<common::Pose2> poses_;
  std::vector<Edge> edges_;
  std::vector<std::size_t> loop_edges_;  ///< loop id -> edge
  std::shared_ptr<const backend::RobustKernel> odom_kernel_, loop_kernel_;
};

}  // namespace slamnav::slam

#include "slamnav/config/Field.h"

template <class V>
void slamnav::slam::GraphParams::visit(V& v) {
  v.field("odom_sigma_xy_m", odom_sigma_xy_m, "odometry edge: constant xy std", config::positive());
  v.field("odom_sigma_xy_per_m", odom_sigma_xy_per_m, "odometry edge: xy std per metre", config::nonNegative());
  v.field("odom_sigma_yaw_deg", odom_sigma_yaw_deg, "odometry edge: constant yaw std", config::positive());
  v.field("odom_sigma_yaw_per_m_deg", odom_sigma_yaw_per_m_deg, "odometry edge: yaw std per metre",
          config::nonNegative());
  v.field("odom_kernel", odom_kernel, "robust kernel of odometry edges",
          config::Choices{{"none", "huber", "cauchy", "dcs"}});
  v.field("odom_kernel_width", odom_kernel_width, "its width", config::positive());
  v.field("loop_kernel", loop_kernel, "robust kernel of loop edges", config::Choices{{"none", "huber", "cauchy", "dcs"}});
  v.field("loop_kernel_width", loop_kernel_width, "its width", config::positive());
  v.field("loop_information_scale", loop_information_scale, "scale of the matcher's information on loop edges",
          config::positive());
  v.field("optimize_every_loops", optimize_every_loops, "solve after this many new loop edges", config::between(1, 1000));
  v.field("loop_max_chi2", loop_max_chi2,
          "global loop consistency: after a solve, remove the worst loop whose chi2 (r'Wr, no kernel) exceeds this and "
          "re-solve without it (0 = off)",
          config::nonNegative());
  v.field("loop_max_removals_per_solve", loop_max_removals_per_solve, "at most this many such removals per solve",
          config::between(1, 100));
  v.field("loop_consistency_window_kf", loop_consistency_window_kf,
          "... and only if the loops with both ends within this many keyframes of its ends do not mostly agree with it",
          config::between(0, 100000));
}
