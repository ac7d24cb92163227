// The DWA cycle: window -> rollouts -> collision filter -> critics.
#include "slamnav/control/DwaController.h"

#include <limits>

#include "slamnav/control/CollisionChecker.h"
#include "slamnav/control/CriticFactory.h"
#include "slamnav/control/DynamicWindow.h"

namespace slamnav::control {

std::string toString(ControlStatus s) {
  switch (s) {
    case ControlStatus::Ok: return "ok";
    case ControlStatus::NoLegalTrajectory: return "no legal trajectory";
    case ControlStatus::EmptyPath: return "empty path";
  }
  return "?";
}

std::size_t closestPathIndex(const std::vector<Eigen::Vector2d>& path, const Eigen::Vector2d& p) {
  std::size_t best = 0;
  double best_d2 = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < path.size(); ++i) {
    const double d2 = (path[i] - p).squaredNorm();
    if (d2 < best_d2) best_d2 = d2, best = i;
  }
  return best;
}

namespace {
// A rollout that passes the goal is scored up to its pose nearest the goal:
// what it does after arriving does not count. Without this, every rollout that
// reaches the goal within the horizon overshoots it and the critics hold the
// robot at about (distance left) / sim_time: an exponential creep to the goal.
// The collision check keeps the whole rollout.
const Trajectory& scoredPart(const Trajectory& t, const Eigen::Vector2d& goal, Trajectory& scratch) {
  std::size_t best = t.poses.size() - 1;
  double best_d2 = (t.poses.back().translation() - goal).squaredNorm();
  for (std::size_t k = 0; k + 1 < t.poses.size(); ++k) {
    const double d2 = (t.poses[k].translation() - goal).squaredNorm();
    if (d2 < best_d2) best_d2 = d2, best = k;
  }
  if (best + 1 == t.poses.size()) return t;
  scratch.cmd = t.cmd, scratch.dt_s = t.dt_s;
  scratch.poses.assign(t.poses.begin(), t.poses.begin() + best + 1);
  return scratch;
}
}  // namespace

DwaController::DwaController(const DwaParams& dwa, const CriticParams& critics, const planning::Footprint& footprint)
    : dwa_(dwa), critics_(makeCritics(critics)), footprint_(footprint) {}

ControlResult DwaController::computeCommand(const ControlInput& in) {
  ControlResult r;
  r.cmd = brakingCommand(in.current, dwa_);
  if (in.path_map.empty()) return r;
  CriticContext ctx{in.T_map_base, in.current, in.path_map, in.costmap, dwa_,
                    closestPathIndex(in.path_map, in.T_map_base.translation()), in.goal_field};
  for (auto& c : critics_) c->prepare(ctx);
  const CollisionChecker checker(in.costmap, footprint_, in.T_map_base, in.scan_points_base, dwa_.scan_margin_m);

  r.best_cost = std::numeric_limits<double>::infinity();
  DwaParams limits = dwa_;
  if (in.max_v_mps > 0) limits.max_v_mps = std::max(limits.min_v_mps + 1e-3, std::min(limits.max_v_mps, in.max_v_mps));
  const Eigen::Vector2d goal = in.path_map.back();
  // Only rollouts that can reach the goal are cut there (the top speed's reach + a step).
  const double reach_m = dwa_.max_v_mps * dwa_.sim_time_s + dwa_.max_v_mps * dwa_.sim_dt_s;
  const bool goal_in_reach = (goal - in.T_map_base.translation()).norm() <= reach_m;
  const std::vector<Velocity2> samples = sampleWindow(dynamicWindow(in.current, limits), limits);
  Trajectory scratch;
  const auto scoreAll = [&](const CollisionChecker& checker) {
    for (const Velocity2& v : samples) {
      Trajectory t = rollout(in.T_map_base, v, dwa_.sim_time_s, dwa_.sim_dt_s);
      ++r.evaluated;
      if (checker.firstCollision(t) >= 0) continue;
      ++r.legal;
      const Trajectory& scored = goal_in_reach ? scoredPart(t, goal, scratch) : t;
      double total = 0;
      for (const auto& c : critics_) total += c->weight() * c->score(scored);
      if (total < r.best_cost) r.best_cost = total, r.best = std::move(t);
    }
  };
  scoreAll(checker);
  if (!r.legal && dwa_.escape_scan_margin_m >= 0) {
    const CollisionChecker exact(in.costmap, footprint_, in.T_map_base, in.scan_points_base,
                                 dwa_.escape_scan_margin_m, /*exact_footprint=*/true);
    scoreAll(exact);
    r.escaped = r.legal > 0;
  }
  r.status = r.legal ? ControlStatus::Ok : ControlStatus::NoLegalTrajectory;
  if (r.legal) r.cmd = r.best.cmd;
  for (auto& c : critics_) c->debrief(r.cmd);
  return r;
}

}  // namespace slamnav::control
