#include "slamnav/slam/Slam2D.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "slamnav/odometry/MatchTarget.h"

namespace slamnav::slam {

using common::Pose2;
using odometry::Points2;

Slam2D::Slam2D(const Slam2DConfig& config)
    : config_(config),
      odometry_(config.odometry, config.matcher),
      keyframe_selector_(config.keyframes),
      loop_matcher_(odometry::makeScanMatcher(config.loop_matcher)),
      wide_matcher_(config.loop_closure.wide_search
                        ? std::make_unique<odometry::CorrelativeMatcher>(config.loop_search, config.loop_matcher)
                        : nullptr),
      refine_matcher_(odometry::makeScanMatcher([&] {
        odometry::MatcherParams m = config.loop_matcher;
        if (config.refinement.degeneracy_min_support > 0) m.degeneracy_min_support = config.refinement.degeneracy_min_support;
        return m;
      }())),
      graph_(config.graph),
      submaps_(config.loop_closure.submap_half_width, config.loop_closure.submap_voxel_m,
               config.odometry.normal_radius_m) {}

ScanOutcome Slam2D::addScan(const odometry::PolarScan& scan, const std::optional<Pose2>& wheel) {
  ScanOutcome out;
  std::optional<Pose2> increment;
  if (wheel && last_wheel_) increment = common::between(*last_wheel_, *wheel);
  if (wheel) last_wheel_ = wheel;
  // 1. Preprocess: valid beams, range limits, laser pose, decimation (not for a
  //    scan the odometry gates, unless the final refinement matches it).
  const auto gate = odometry_.gate(scan.stamp_s, increment);
  using Gate = odometry::LidarOdometry::Gate;
  const bool need_points = gate == Gate::Register || (gate == Gate::Gated && config_.refinement.enabled);
  const Points2 points = need_points ? odometry::preprocessScan(scan, config_.preprocess) : Points2{};
  // 2. Odometry: scan-to-local-map, the wheel increment as prior.
  const odometry::OdometryResult odo = odometry_.registerFrame(points, scan.stamp_s, increment);
  out.registered = odo.registered;
  if (odo.gated)
    ++stats_.scans_gated;
  else if (!odo.registered)
    ++stats_.registration_failures;
  // 3. Keyframe decision (speed-adaptive distance needs the speed).
  double speed = 0;
  if (last_pose_) {
    const double step_m = std::hypot(odo.T_odom_base.x - last_pose_->x, odo.T_odom_base.y - last_pose_->y);
    path_m_ += step_m;
    const double dt = scan.stamp_s - last_stamp_s_;
    if (dt > 0) speed = step_m / dt;
  }
  last_pose_ = odo.T_odom_base;
  last_stamp_s_ = scan.stamp_s;
  // A gated scan never becomes a keyframe: the next registered one does.
  out.keyframe = !odo.gated &&
                 keyframe_selector_.update(odo.T_odom_base, scan.stamp_s, speed) != odometry::KeyframeReason::None;
  assembler_.addScan(scan.stamp_s, odo.T_odom_base, out.keyframe);
  {
    ScanRecord rec;
    rec.stamp_s = scan.stamp_s;
    rec.registered = odo.registered, rec.keyframe = out.keyframe, rec.recovered = odo.recovered;
    rec.gated = odo.gated, rec.standing = odo.standing;
    rec.degenerate_dims = odo.match.degenerate_dims;
    rec.overlap = odo.match.overlap, rec.fitness_m = odo.match.fitness_m;
    rec.localizability = odo.match.localizability;
    rec.weak_axis_odom = odo.T_odom_base.rotation() * odo.match.weak_axis;
    rec.T_odom_base = odo.T_odom_base;
    if (increment) rec.wheel_increment = *increment;
    scan_records_.push_back(rec);
  }
  // 4. Keyframe into the graph, then look for loops to it.
  if (out.keyframe) {
    addKeyframe(odo.T_odom_base, points, scan.stamp_s);
    const std::size_t k = graph_.size() - 1;
    if (config_.loop_closure.enabled && k % config_.loop_closure.every_keyframes == 0)
      out.loops_accepted = closeLoops(k, scan.stamp_s);
  }
  if (config_.refinement.enabled) {
    scan_points_.push_back(out.keyframe ? Points2{} : points);  // a keyframe's points are in kf_points_
    scan_keyframe_.push_back(graph_.size() > 0 ? graph_.size() - 1 : 0);
    // A standing scan follows the last registered one; a gated moving one is refined.
    scan_is_keyframe_.push_back(out.keyframe ? 1 : (odo.standing ? 2 : 0));
    const std::size_t i = scan_reference_.size();
    scan_reference_.push_back(odo.standing && i > 0 ? scan_reference_[i - 1] : i);
  }
  ++stats_.scans;
  return out;
}

void Slam2D::addKeyframe(const Pose2& T_odom_base, const Points2& points, double stamp_s) {
  // The assembler already holds this keyframe; the previous one is next to last.
  const std::size_t count = assembler_.keyframeCount();
  if (count == 1) {
    graph_.addKeyframe(T_odom_base);
  } else {
    const std::size_t prev = count - 2;
    const Pose2 T_prev_cur = common::between(assembler_.keyframeOdomPose(prev), T_odom_base);
    graph_.addKeyframe(graph_.pose(prev) * T_prev_cur);
    graph_.addOdometry(prev, prev + 1, T_prev_cur);
    graph_.update();  // places the new pose by composition: no solve
  }
  kf_points_.push_back(points);
  kf_path_m_.push_back(path_m_);
  kf_stamps_.push_back(stamp_s);
  ++stats_.keyframes;
}

std::size_t Slam2D::closeLoops(std::size_t k, double stamp_s) {
  // The gate grows with the current pose's marginal uncertainty (seed 000 §2.3);
  // a factorisation per keyframe is not needed, the covariance changes slowly.
  if (k % config_.loop_candidates.covariance_every_keyframes == 0 || !current_cov_)
    if (auto c = graph_.positionCovariance(k)) current_cov_ = *c;
  std::vector<KeyframeSummary> summaries(graph_.size());
  for (std::size_t i = 0; i < graph_.size(); ++i) summaries[i] = {graph_.pose(i), kf_path_m_[i], Eigen::Matrix2d::Zero()};
  if (current_cov_) summaries[k].cov_xy = *current_cov_;
  const double sigma_m = current_cov_ ? std::sqrt(std::max(0.0, current_cov_->trace())) : 0.0;
  std::size_t accepted = 0;
  for (const LoopCandidate& c : findLoopCandidates(summaries, k, config_.loop_candidates)) {
    ++stats_.loop_candidates;
    const auto submap = submaps_.get(kf_points_, graph_.poses(), c.keyframe);
    LoopRecord rec{k, c.keyframe, stamp_s, c.distance_m, c.gate_m, {}, -1};
    rec.decision = verifyLoop(kf_points_[k], *submap, graph_.pose(c.keyframe), graph_.pose(k),
                              kf_path_m_[k] - kf_path_m_[c.keyframe], sigma_m, *loop_matcher_, wide_matcher_.get(),
                              config_.loop_closure);
    if (rec.decision.accepted) {
      rec.graph_loop = graph_.addLoop(c.keyframe, k, rec.decision.T_cand_cur, rec.decision.information);
      record_of_loop_.push_back(loops_.size());
      ++accepted;
      ++stats_.loops_accepted;
      ++pending_loops_;
    } else {
      ++stats_.loops_rejected;
    }
    loops_.push_back(rec);
  }
  if (pending_loops_ >= config_.graph.optimize_every_loops) solve();
  return accepted;
}

void Slam2D::injectLoop(std::size_t from, std::size_t to, const Pose2& T, const Eigen::Matrix3d& information,
                        const std::string& reason) {
  LoopRecord rec;
  rec.current = to, rec.candidate = from, rec.stamp_s = kf_stamps_.at(to);
  rec.decision.accepted = true, rec.decision.reason = reason, rec.decision.T_cand_cur = T;
  rec.decision.information = information;
  rec.graph_loop = graph_.addLoop(from, to, T, information);
  record_of_loop_.push_back(loops_.size());
  loops_.push_back(rec);
  ++stats_.loop_candidates, ++stats_.loops_accepted;
  solve();
}

std::size_t Slam2D::enforceLoopConsistency(const std::vector<Pose2>& before, const backend::OptimizerParams* batch) {
  const GraphParams& g = config_.graph;
  if (g.loop_max_chi2 <= 0) return 0;
  std::size_t removed = 0;
  for (std::uint32_t round = 0; round < g.loop_max_removals_per_solve; ++round) {
    // Loops over the bound, worst first; the first one its neighbours do not back goes.
    std::vector<std::pair<double, std::size_t>> over;
    std::vector<LoopEdge2> active;
    for (std::size_t id = 0; id < graph_.loopsAdded(); ++id) {
      if (!graph_.loopActive(id)) continue;
      active.push_back(graph_.loopEdge(id));
      const double c = graph_.loopChi2(id);
      if (c > g.loop_max_chi2) over.push_back({c, id});
    }
    std::sort(over.begin(), over.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
    bool any = false;
    for (const auto& [chi2, id] : over) {
      const LoopSupport s =
          loopSupport(graph_.loopEdge(id), active, graph_.poses(), g.loop_consistency_window_kf, g.loop_max_chi2);
      if (!graphRejects(s)) continue;
      LoopDecision& d = loops_[record_of_loop_[id]].decision;
      char buf[200];
      std::snprintf(buf, sizeof buf,
                    "inconsistent with the graph (chi2 %.1f > loop_max_chi2; neighbours agree %d / disagree %d; was %s)",
                    chi2, s.consistent, s.inconsistent, d.reason.c_str());
      d.accepted = false, d.reason = buf;
      --stats_.loops_accepted, ++stats_.loops_rejected, ++stats_.loops_removed;
      graph_.removeLoop(id, before, batch);
      ++removed;
      any = true;
      break;
    }
    if (!any) break;
  }
  return removed;
}

void Slam2D::solve() {
  const std::vector<Pose2> before = graph_.poses();
  graph_.update();
  enforceLoopConsistency(before, nullptr);
  ++stats_.optimizations;
  pending_loops_ = 0;
  current_cov_.reset();  // loops shrink the uncertainty
}

void Slam2D::finish() {
  if (graph_.loopCount() > 0) {
    const std::vector<Pose2> before = graph_.poses();
    backend::OptimizeResult r = graph_.optimize(config_.optimizer);
    if (enforceLoopConsistency(before, &config_.optimizer) > 0) r = graph_.optimize(config_.optimizer);
    ++stats_.optimizations;
    stats_.final_chi2 = r.final_chi2;
    stats_.final_termination = backend::terminationName(r.termination);
  }
  const std::vector<double> w = graph_.loopWeights();
  for (std::size_t id = 0; id < w.size(); ++id) {
    LoopRecord& rec = loops_[record_of_loop_[id]];
    rec.final_weight = w[id];
    rec.final_chi2 = graph_.loopChi2(id);
  }
  if (config_.refinement.enabled && graph_.size() > 0) {
    refined_ = assembler_.assemble(graph_.poses());
    std::vector<Pose2> poses;
    for (const auto& p : refined_) poses.push_back(p.pose);
    const RefinementStats r = refineScanPoses(poses, scan_points_, scan_keyframe_, scan_is_keyframe_, kf_points_, graph_.poses(),
                                              submaps_, *refine_matcher_, config_.refinement);
    // A standing scan keeps its front-end offset from the registered scan before it.
    for (std::size_t i = 0; i < poses.size(); ++i)
      if (scan_is_keyframe_[i] == 2 && scan_reference_[i] != i)
        poses[i] = poses[scan_reference_[i]] *
                   common::between(scan_records_[scan_reference_[i]].T_odom_base, scan_records_[i].T_odom_base);
    for (std::size_t i = 0; i < poses.size(); ++i) refined_[i].pose = poses[i];
    stats_.scans_refined = r.refined;
  }
}

std::vector<StampedPose2> Slam2D::trajectory() const {
  return refined_.empty() ? assembler_.assemble(graph_.poses()) : refined_;
}

std::vector<StampedPose2> Slam2D::keyframes() const {
  std::vector<StampedPose2> out;
  for (std::size_t k = 0; k < graph_.size(); ++k) out.push_back({kf_stamps_[k], graph_.pose(k)});
  return out;
}

}  // namespace slamnav::slam
