#include "slamnav/navigation/NavigatorCore.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "slamnav/control/CollisionChecker.h"
#include "slamnav/control/RotateInPlace.h"
#include "slamnav/control/critics/GoalDistanceCritic.h"
#include "slamnav/navigation/PseudoScan.h"
#include "slamnav/planning/CostmapWindow.h"
#include "slamnav/planning/InflationLayer.h"
#include "slamnav/planning/PathBlocked.h"
#include "slamnav/planning/PathSmoother.h"

namespace slamnav::navigation {

std::string toString(NavPhase p) {
  switch (p) {
    case NavPhase::Idle: return "idle";
    case NavPhase::Planning: return "planning";
    case NavPhase::Following: return "following";
    case NavPhase::Recovering: return "recovering";
    case NavPhase::Relocalizing: return "relocalizing";
    case NavPhase::Arrived: return "arrived";
    case NavPhase::Failed: return "failed";
  }
  return "?";
}

std::string toString(FailureReason r) {
  switch (r) {
    case FailureReason::None: return "none";
    case FailureReason::StartOccupied: return "start occupied";
    case FailureReason::GoalOccupied: return "goal occupied";
    case FailureReason::NoPath: return "no path";
    case FailureReason::TimedOut: return "timed out";
    case FailureReason::Stuck: return "stuck";
    case FailureReason::LocalizationLost: return "localization lost";
  }
  return "?";
}

namespace {

FailureReason reasonOf(planning::PlanStatus s) {
  using S = planning::PlanStatus;
  switch (s) {
    case S::StartOutsideMap:
    case S::StartOccupied: return FailureReason::StartOccupied;
    case S::GoalOutsideMap:
    case S::GoalOccupied: return FailureReason::GoalOccupied;
    case S::TimedOut: return FailureReason::TimedOut;
    default: return FailureReason::NoPath;
  }
}

// The planner's costmap: inflated for the circumscribed circle + margin (see NavigatorParams).
planning::Costmap planningCostmap(const planning::OccupancyGrid& map, const planning::Footprint& fp,
                                  const NavigatorConfig& c, bool narrow) {
  const double r = narrow ? fp.inscribedRadius() + c.navigator.narrow_margin_m
                          : fp.circumscribedRadius() + c.navigator.planning_margin_m;
  return planning::buildStaticCostmap(map, planning::Footprint::circle(r), c.inflation);
}

}  // namespace

NavigatorCore::NavigatorCore(const NavigatorConfig& config, const planning::OccupancyGrid& prior_map,
                             const planning::Footprint& footprint)
    : cfg_(config),
      footprint_(footprint),
      prior_(prior_map),
      static_(planningCostmap(prior_map, footprint, config, false)),
      layer_(static_, config.dynamic_layer),
      planner_(config.astar),
      dwa_(config.dwa, config.critics, footprint),
      oscillation_(config.oscillation),
      progress_(config.progress),
      rotate_(config.rotate_recovery),
      backup_(config.backup_recovery) {}

void NavigatorCore::setGoals(std::vector<Goal> goals) {
  goals_ = std::move(goals);
  goal_index_ = 0;
  goal_latched_ = false;
  last_pose_.reset();
  path_.clear();
  phase_ = goals_.empty() ? NavPhase::Idle : NavPhase::Planning;
  reason_ = FailureReason::None;
  detail_.clear();
  request_start_s_ = -1;
  no_legal_cycles_ = recoveries_in_row_ = stalled_in_row_ = 0;
  oscillation_.reset();
  progress_.reset();
}

NavOutput NavigatorCore::fail(FailureReason r, const std::string& detail) {
  phase_ = NavPhase::Failed, reason_ = r, detail_ = detail;
  return {phase_, reason_, detail_, {}};
}

// One cycle: 1. terminal phases stay put, 2. the request's time budget,
// 3. the scan into the dynamic layer, 4. the phase's own step.
NavOutput NavigatorCore::step(const NavInput& in) {
  if (phase_ == NavPhase::Idle || phase_ == NavPhase::Arrived || phase_ == NavPhase::Failed)
    return {phase_, reason_, detail_, {}};
  ++stats_.cycles;
  if (request_start_s_ < 0) request_start_s_ = in.stamp_s;
  const double budget = cfg_.navigator.time_limit_s;
  if (budget > 0 && in.stamp_s - request_start_s_ > budget)
    return fail(FailureReason::TimedOut, "no arrival within " + std::to_string(budget) + " s");
  if (!in.pose_valid) return relocalizing(in);
  if (phase_ == NavPhase::Relocalizing) {
    // Relocalized: the path, the progress and the costmap marks belong to the old pose.
    stats_.time_lost_s += in.stamp_s - lost_last_s_;
    layer_ = planning::DynamicLayer(static_, cfg_.dynamic_layer);
    last_pose_.reset();
    oscillation_.reset();
    progress_.reset();
    goal_latched_ = false;
    no_legal_cycles_ = 0;
    phase_ = NavPhase::Planning;
  }
  layer_.addScan(pseudoScan(in.obstacles_base, in.T_map_base, in.stamp_s, cfg_.navigator.scan_bins,
                            cfg_.dynamic_layer.clear_max_range_m));
  layer_.decay(in.stamp_s);
  // A relocalized pose: the path and the progress bookkeeping belong to the old one.
  const bool jumped = last_pose_ && (in.T_map_base.translation() - last_pose_->translation()).norm() >
                                        cfg_.navigator.replan_jump_m;
  last_pose_ = in.T_map_base;
  if (jumped) {
    // The scans since the robot was really elsewhere were marked at the wrong
    // pose: ghost obstacles (e.g. across the best route) the replan must not see.
    layer_ = planning::DynamicLayer(static_, cfg_.dynamic_layer);
    layer_.addScan(pseudoScan(in.obstacles_base, in.T_map_base, in.stamp_s, cfg_.navigator.scan_bins,
                              cfg_.dynamic_layer.clear_max_range_m));
  }
  if (jumped && phase_ != NavPhase::Planning) {
    oscillation_.reset();
    progress_.reset();
    goal_latched_ = false;
    phase_ = NavPhase::Planning;
  }
  switch (phase_) {
    case NavPhase::Planning: return plan(in, planningCostmapNow(in.stamp_s));
    case NavPhase::Following: return follow(in);
    case NavPhase::Recovering: return recover(in);
    default: return {phase_, reason_, detail_, {}};
  }
}

// A* on the live costmap, on the static one when live obstacles close every way
// (they move; the controller and the blocked check deal with them), then smoothing.
NavOutput NavigatorCore::plan(const NavInput& in, const planning::Costmap& live) {
  ++stats_.plans;
  last_plan_s_ = last_blocked_check_s_ = in.stamp_s;
  const planning::Costmap* used = nullptr;
  const planning::PlanResult r = planWithFallbacks(in, live, used);
  if (!r.ok())
    return fail(reasonOf(r.status), "goal " + std::to_string(goal_index_) + ": " + planning::toString(r.status));
  path_ = planning::smoothPath(r.points, *used, cfg_.smoother).points;
  if (cfg_.critics.goal_distance_metric == "grid") {
    // The field covers the path's box grown by half the controller window.
    Eigen::Vector2d lo = in.T_map_base.translation(), hi = lo;
    for (const auto& p : path_) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    const Eigen::Vector2d grow = Eigen::Vector2d::Constant(0.5 * cfg_.navigator.local_window_m + 1.0);
    goal_field_ = planning::distanceFromGoal(*used, goals_[goal_index_].xy_map, cfg_.astar.allow_unknown, lo - grow,
                                             hi + grow);
  }
  phase_ = NavPhase::Following;
  align_pending_ = cfg_.navigator.align_to_path_deg > 0;
  return follow(in);
}

// Live costmap, then the static one, then (once, for good) the static one
// rebuilt for the inscribed radius. `used` is the costmap the path was found on.
planning::PlanResult NavigatorCore::planWithFallbacks(const NavInput& in, const planning::Costmap& live,
                                                      const planning::Costmap*& used) {
  const Eigen::Vector2d from = in.T_map_base.translation(), goal = goals_[goal_index_].xy_map;
  planning::PlanResult r = planner_.plan(live, from, goal);
  used = &live;
  if (r.ok() || r.status == planning::PlanStatus::TimedOut) return r;
  r = planner_.plan(static_, from, goal);
  used = &static_;
  // Narrow only for a map without a wide enough way, not for a robot that
  // ended up close to a wall (start occupied): that is what recoveries are for.
  const bool map_too_tight = r.status == planning::PlanStatus::NoPath || r.status == planning::PlanStatus::GoalOccupied;
  if (r.ok() || narrowed_ || !map_too_tight) return r;
  narrowed_ = true;
  static_ = planningCostmap(prior_, footprint_, cfg_, true);
  control::DwaParams dwa = cfg_.dwa;
  dwa.scan_margin_m = std::min(dwa.scan_margin_m, cfg_.navigator.narrow_scan_margin_m);
  dwa_ = control::DwaController(dwa, cfg_.critics, footprint_);
  return planner_.plan(static_, from, goal);
}

bool NavigatorCore::pathBlocked(const NavInput& in, planning::Costmap& live_out) {
  live_out = layer_.apply(static_, in.stamp_s);
  last_blocked_check_s_ = in.stamp_s;
  const std::size_t from = control::closestPathIndex(path_, in.T_map_base.translation());
  return planning::isPathBlocked(path_, live_out, from, cfg_.astar.allow_unknown);
}

// Arrival, replanning triggers (blocked path, optional clock), DWA, stuck detection.
NavOutput NavigatorCore::follow(const NavInput& in) {
  const Goal& goal = goals_[goal_index_];
  const double d = (in.T_map_base.translation() - goal.xy_map).norm();
  if (d <= goal.tolerance_m) goal_latched_ = true;
  else if (d > goal.tolerance_m + 0.15) goal_latched_ = false;
  if (goal_latched_) {
    if (goal.yaw_rad) {
      const double e = common::wrapAngle(*goal.yaw_rad - in.T_map_base.yaw);
      if (std::abs(e) > goal.yaw_tolerance_rad || std::abs(in.velocity.w_radps) > 0.2) {
        // A polygon footprint sweeps other cells while it turns: never turn into an obstacle.
        if (turnCollides(in, e)) return fail(FailureReason::Stuck, "turning to the goal heading would collide");
        progress_.reset();
        return running(control::rotateTowards(e, in.velocity, cfg_.rotate_recovery.rotate));
      }
    }
    goal_latched_ = false;
    if (++goal_index_ == goals_.size()) {
      phase_ = NavPhase::Arrived;
      return {phase_, FailureReason::None, "", {}};
    }
    phase_ = NavPhase::Planning;
    return plan(in, planningCostmapNow(in.stamp_s));
  }
  const auto& nav = cfg_.navigator;
  if (in.stamp_s - last_blocked_check_s_ >= nav.blocked_check_period_s) {
    planning::Costmap live;
    if (pathBlocked(in, live)) return ++stats_.blocked_replans, plan(in, planningCostmapNow(in.stamp_s));
    if (nav.replan_period_s > 0 && in.stamp_s - last_plan_s_ >= nav.replan_period_s)
      return plan(in, planningCostmapNow(in.stamp_s));
  }
  if (align_pending_) {
    // The path's heading 0.5 m ahead; turn to it in place when far off (never into an obstacle).
    const std::size_t from = control::closestPathIndex(path_, in.T_map_base.translation());
    const Eigen::Vector2d ahead = path_[control::carrotIndex(path_, from, 0.5)] - in.T_map_base.translation();
    const double e = ahead.norm() > 0.1 ? common::wrapAngle(std::atan2(ahead.y(), ahead.x()) - in.T_map_base.yaw) : 0.0;
    const double threshold = (progress_started_align_ ? 10.0 : nav.align_to_path_deg) * M_PI / 180;
    if (std::abs(e) > threshold && !turnCollides(in, e)) {
      progress_started_align_ = true;
      // A turn that never ends (a base that does not move) is caught by the progress checker.
      if (!progress_.update(in.T_map_base, in.stamp_s)) return startRecovery(in, "no progress");
      return running(control::rotateTowards(e, in.velocity, cfg_.rotate_recovery.rotate));
    }
    align_pending_ = progress_started_align_ = false;
  }
  if ((in.T_map_base.translation() - T_map_recovered_.translation()).norm() > nav.recovery_reset_m)
    recoveries_in_row_ = 0;
  const planning::Costmap local =
      layer_.apply(planning::extractWindow(static_, in.T_map_base.translation(), nav.local_window_m), in.stamp_s);
  const double a = nav.approach_decel_mps2;
  const double v_cap = a > 0 ? std::sqrt(2 * a * std::max(0.0, d - 0.5 * goal.tolerance_m)) + 0.05 : 0.0;
  const control::ControlResult r = dwa_.computeCommand({in.T_map_base, in.velocity, path_, local, in.obstacles_base,
                                                        goal_field_.empty() ? nullptr : &goal_field_, v_cap});
  no_legal_cycles_ = r.status == control::ControlStatus::Ok ? 0 : no_legal_cycles_ + 1;
  if (no_legal_cycles_ >= nav.max_no_legal_cycles) return startRecovery(in, "no legal trajectory");
  if (oscillation_.update(in.stamp_s, r.cmd, in.T_map_base)) return startRecovery(in, "oscillating");
  if (!progress_.update(in.T_map_base, in.stamp_s)) return startRecovery(in, "no progress");
  return running(r.cmd);
}

// The footprint at every 2 deg between the current heading and the goal
// heading (the way rotateTowards turns), against the costmap and the scan.
// Only a collision the turn brings counts: a circle already within the scan
// margin of a wall may still turn on the spot.
bool NavigatorCore::turnCollides(const NavInput& in, double yaw_error_rad) {
  const planning::Costmap local = layer_.apply(
      planning::extractWindow(static_, in.T_map_base.translation(), cfg_.navigator.local_window_m), in.stamp_s);
  const control::CollisionChecker checker(local, footprint_, in.T_map_base, in.obstacles_base,
                                          dwa_.params().scan_margin_m);
  if (checker.collides(in.T_map_base)) return false;
  const double step = 2.0 * M_PI / 180.0;
  const int n = static_cast<int>(std::ceil(std::abs(yaw_error_rad) / step));
  for (int k = 1; k <= n; ++k) {
    common::Pose2 T = in.T_map_base;
    T.yaw = common::wrapAngle(T.yaw + yaw_error_rad * k / n);
    if (checker.collides(T)) return true;
  }
  return false;
}

NavOutput NavigatorCore::startRecovery(const NavInput& in, const std::string& why) {
  if (recoveries_in_row_ >= cfg_.navigator.max_recoveries)
    return fail(FailureReason::Stuck, why + " after " + std::to_string(recoveries_in_row_) + " recoveries");
  ++recoveries_in_row_, ++stats_.recoveries;
  T_map_recovery_start_ = in.T_map_base, recovery_start_s_ = in.stamp_s;
  backing_up_ = !backing_up_;  // alternate: back up first, then rotate, ...
  if (backing_up_) backup_.start(in.T_map_base, in.stamp_s);
  else rotate_.start(in.T_map_base, in.stamp_s);
  phase_ = NavPhase::Recovering;
  no_legal_cycles_ = 0;
  return recover(in);
}

// Lost: brake, then spin in place so the relocalizer sees the surroundings
// from new headings. The spin is checked against this cycle's scan only (the
// map pose is unknown): the footprint turned by up to 0.5 s of spin must not
// contain a scan point; if one way is blocked the other is tried, if both are
// the robot stands still. Fails after lost_timeout_s.
NavOutput NavigatorCore::relocalizing(const NavInput& in) {
  const auto& nav = cfg_.navigator;
  if (phase_ != NavPhase::Relocalizing) {
    phase_ = NavPhase::Relocalizing;
    lost_since_s_ = lost_last_s_ = in.stamp_s;
    lost_yaw_rad_ = 0;
    ++stats_.lost_episodes;
  }
  stats_.time_lost_s += in.stamp_s - lost_last_s_;
  lost_yaw_rad_ += std::abs(in.velocity.w_radps) * (in.stamp_s - lost_last_s_);
  lost_last_s_ = in.stamp_s;
  if (nav.lost_timeout_s > 0 && in.stamp_s - lost_since_s_ > nav.lost_timeout_s) {
    char why[160];
    std::snprintf(why, sizeof why, "no relocalization within %.0f s (spun %.0f deg while lost)", nav.lost_timeout_s,
                  lost_yaw_rad_ * 180 / M_PI);
    return fail(FailureReason::LocalizationLost, why);
  }
  control::RotateParams spin = cfg_.rotate_recovery.rotate;
  // Braking within the acceleration limits (both speeds towards zero).
  const auto towardsZero = [](double x, double step) { return x > 0 ? std::max(0.0, x - step) : std::min(0.0, x + step); };
  const control::Velocity2 brake{towardsZero(in.velocity.v_mps, spin.acc_v_mps2 * spin.period_s),
                                 towardsZero(in.velocity.w_radps, spin.acc_w_radps2 * spin.period_s)};
  if (nav.lost_rotate_w_radps <= 0 || std::abs(in.velocity.v_mps) > 0.05) return running(brake);
  spin.max_w_radps = std::min(spin.max_w_radps, nav.lost_rotate_w_radps);
  spin.min_w_radps = std::min(spin.min_w_radps, spin.max_w_radps);
  const double margin = dwa_.params().scan_margin_m;
  const auto sweepCollides = [&](double dir) {
    const double ahead = dir * spin.max_w_radps * cfg_.rotate_recovery.check_ahead_s;
    for (const auto& p : in.obstacles_base) {
      if (p.norm() > footprint_.circumscribedRadius() + margin || footprint_.contains(p, margin)) continue;
      for (int k = 1; k <= 8; ++k) {  // only contacts the turn brings count
        const double a = -ahead * k / 8;  // the footprint turned by -a: the point turned by a
        if (footprint_.contains({std::cos(a) * p.x() - std::sin(a) * p.y(), std::sin(a) * p.x() + std::cos(a) * p.y()},
                                margin))
          return true;
      }
    }
    return false;
  };
  // A circle turns on the spot whatever is near; a polygon must sweep free.
  if (!footprint_.isCircle() && sweepCollides(lost_dir_)) {
    lost_dir_ = -lost_dir_;
    if (sweepCollides(lost_dir_)) return running(brake);
  }
  return running(control::rotateTowards(lost_dir_ * M_PI, in.velocity, spin));
}

// The running recovery (each has its own time limit); when it ends, replan.
NavOutput NavigatorCore::recover(const NavInput& in) {
  const planning::Costmap local = layer_.apply(
      planning::extractWindow(static_, in.T_map_base.translation(), cfg_.navigator.local_window_m), in.stamp_s);
  const control::CollisionChecker checker(local, footprint_, in.T_map_base, in.obstacles_base,
                                          dwa_.params().scan_margin_m);
  const control::RecoveryStep s = backing_up_ ? backup_.step(in.T_map_base, in.velocity, in.stamp_s, checker)
                                              : rotate_.step(in.T_map_base, in.velocity, in.stamp_s, checker);
  // A recovery that has not moved the base at all by now: the base does not follow the commands.
  const auto& nav = cfg_.navigator;
  const bool unmoved = (in.T_map_base.translation() - T_map_recovery_start_.translation()).norm() < 0.02 &&
                       std::abs(common::wrapAngle(in.T_map_base.yaw - T_map_recovery_start_.yaw)) < 2 * M_PI / 180;
  const bool stalled = s.status == control::RecoveryStatus::Running && unmoved &&
                       in.stamp_s - recovery_start_s_ >= nav.recovery_stall_s;
  if (s.status == control::RecoveryStatus::Running && !stalled) return running(s.cmd);
  stalled_in_row_ = stalled || (s.status == control::RecoveryStatus::TimedOut && unmoved) ? stalled_in_row_ + 1 : 0;
  if (nav.max_stalled_recoveries > 0 && stalled_in_row_ >= nav.max_stalled_recoveries) {
    char why[160];
    std::snprintf(why, sizeof why, "the base did not move in %d recoveries in a row (%.1f s each)", stalled_in_row_,
                  nav.recovery_stall_s);
    return fail(FailureReason::Stuck, why);
  }
  T_map_recovered_ = in.T_map_base;
  oscillation_.reset();
  progress_.reset();
  phase_ = NavPhase::Planning;
  return plan(in, planningCostmapNow(in.stamp_s));
}

// The planner's live costmap: static + dynamic layer; with inflate_marks the
// marked cells also join the prior map as obstacles and get the static
// inflation (the dynamic layer's own cost has no graded zone, so A* hugs new
// obstacles at the inscribed radius).
planning::Costmap NavigatorCore::planningCostmapNow(double now_s) {
  layer_.decay(now_s);
  if (!cfg_.navigator.inflate_marks || layer_.markCount() == 0) return layer_.apply(static_, now_s);
  planning::OccupancyGrid grid = prior_;
  const auto& g = grid.geometry;
  for (int cy = 0; cy < g.height; ++cy)
    for (int cx = 0; cx < g.width; ++cx)
      if (layer_.isMarked(cx, cy)) grid.at(cx, cy) = planning::OccupancyGrid::kOccupied;
  return layer_.apply(planningCostmap(grid, footprint_, cfg_, narrowed_), now_s);
}

}  // namespace slamnav::navigation
