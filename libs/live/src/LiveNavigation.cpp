#include "slamnav/live/LiveNavigation.h"

#include <cmath>
#include <cstdio>

#include "slamnav/common/ThreadCpuClock.h"
#include "slamnav/live/LiveLocalization.h"
#include "slamnav/live/SimBase.h"
#include "slamnav/navigation/Navigator.h"
#include "slamnav/navigation/SlamnavNavigator.h"
#include "slamnav/planning/MrptGridAdapter.h"
#include "slamnav/sim/OptimalPath.h"
#include "slamnav/sim/WorldMap.h"

namespace slamnav::live {
namespace {

/// A goal waits this long for a localized pose before it fails.
constexpr double kWaitForLocalizationS = 30.0;

double distanceTo(const common::Pose2& p, const LiveGoal& g) { return std::hypot(p.x - g.x, p.y - g.y); }

}  // namespace

LiveNavigation::LiveNavigation(const navigation::NavigatorConfig& config, const sim::RobotParams& robot,
                               const LiveParams& live, std::shared_ptr<const sim::WorldMap> map,
                               std::vector<LiveGoal> goals, BaseAdapter& base, const LiveLocalization& localization,
                               std::shared_ptr<SimBase> truth)
    : config_(navigation::withRobotLimits(config, robot)), robot_(robot), live_(live), map_(std::move(map)),
      base_(base), loc_(localization), truth_(std::move(truth)) {
  for (auto& g : goals) {
    GoalOutcome o;
    o.goal = std::move(g);
    goals_.push_back(std::move(o));
  }
  period_s_ = config_.dwa.control_period_s;
  distance_ = sim::obstacleDistance(*map_);
  auto core = std::make_unique<navigation::NavigatorCore>(config_, planning::fromMrpt(map_->grid()),
                                                          navigation::footprintOf(robot_));
  nav_ = std::make_unique<navigation::Navigator>(base_.robot(), std::move(core));
}

LiveNavigation::~LiveNavigation() = default;

std::size_t LiveNavigation::arrived() const {
  std::size_t n = 0;
  for (const auto& g : goals_) n += g.outcome == "arrived";
  return n;
}

void LiveNavigation::startGoal(double now_s) {
  // A goal starts once the localizer has a pose (tracking or degraded, not lost).
  const auto pose = loc_.poseNow();
  if (!pose) {
    if (waiting_since_s_ < 0) waiting_since_s_ = now_s;
    if (now_s - waiting_since_s_ > kWaitForLocalizationS)
      endGoal("failed", "localization not available",
              "no localized pose within " + std::to_string(int(kWaitForLocalizationS)) + " s", now_s);
    return;
  }
  waiting_since_s_ = -1;
  GoalOutcome& g = goals_[current_];
  const sim::Shape2 body = robot_.shape();
  const double radius = body.isCircle() ? body.radius() : -body.signedDistance({0, 0});
  if (const auto best = sim::shortestGridPath(*map_, distance_, radius, pose->translation(), {g.goal.x, g.goal.y}))
    g.optimal_length_m = best->length_m;
  navigation::Goal goal;
  goal.xy_map = {g.goal.x, g.goal.y};
  goal.tolerance_m = live_.goal_tolerance_m;
  goal.yaw_rad = g.goal.yaw_rad;
  goal.yaw_tolerance_rad = live_.goal_yaw_tolerance_deg * M_PI / 180;
  g.plans = nav_->core().stats().plans;
  g.recoveries = nav_->core().stats().recoveries;
  nav_->navigateTo({goal});
  active_ = true;
  goal_start_s_ = now_s;
  last_pose_ = pose;
}

void LiveNavigation::endGoal(const std::string& outcome, const std::string& reason, const std::string& detail,
                             double now_s) {
  GoalOutcome& g = goals_[current_];
  g.outcome = outcome;
  g.reason = reason;
  g.detail = detail;
  g.time_s = active_ ? now_s - goal_start_s_ : 0.0;
  if (const auto pose = loc_.poseNow()) g.final_error_m = distanceTo(*pose, g.goal);
  if (truth_) g.true_final_error_m = distanceTo(truth_->truthAt(now_s).T_world_base, g.goal);
  if (active_) {
    g.plans = nav_->core().stats().plans - g.plans;
    g.recoveries = nav_->core().stats().recoveries - g.recoveries;
  } else {
    g.plans = g.recoveries = 0;
  }
  active_ = false;
  waiting_since_s_ = -1;
  ++current_;
  phase_ = outcome;
}

void LiveNavigation::sampleTruth(double now_s) {
  if (!truth_) return;
  const common::Pose2 T = truth_->truthAt(now_s).T_world_base;
  if (last_true_) true_path_m_ += (T.translation() - last_true_->translation()).norm();
  last_true_ = T;
  const sim::Shape2 body = robot_.shape();
  double clearance = 2.0;
  const common::Pose2 T_base_world = T.inverse();
  for (const auto& c : map_->occupiedNear(T.translation(), body.boundingRadius() + 2.0))
    clearance = std::min(clearance, body.signedDistance(T_base_world * c) - 0.5 * map_->resolution());
  min_clearance_m_ = std::min(min_clearance_m_, clearance);
  const bool touching = clearance < 0;
  collisions_ += touching && !touching_;
  touching_ = touching;
  if (const auto pose = loc_.poseNow()) {
    const double e = (pose->translation() - T.translation()).norm();
    loc_error_sum_m_ += e;
    loc_error_max_m_ = std::max(loc_error_max_m_, e);
    ++loc_error_samples_;
  }
}

void LiveNavigation::step(double now_s) {
  if (done()) return;
  if (base_.emergencyStopped()) {
    const auto events = base_.events();
    abort("emergency stop", events.empty() ? std::string() : events.back(), now_s);
    return;
  }
  if (!active_) startGoal(now_s);
  if (!active_) return;
  const double cpu0 = common::threadCpuMs();
  const navigation::NavOutput out = nav_->step();
  const double cpu = common::threadCpuMs() - cpu0;
  ++timings_.cycles;
  timings_.cpu_ms_sum += cpu;
  timings_.cpu_ms_max = std::max(timings_.cpu_ms_max, cpu);
  if (const auto pose = loc_.poseNow()) {
    if (last_pose_) goals_[current_].path_length_m += (pose->translation() - last_pose_->translation()).norm();
    last_pose_ = pose;
  }
  sampleTruth(now_s);
  phase_ = navigation::toString(out.phase);
  if (out.phase == navigation::NavPhase::Arrived) endGoal("arrived", "", "", now_s);
  else if (out.phase == navigation::NavPhase::Failed)
    endGoal("failed", navigation::toString(out.reason), out.detail, now_s);
}

void LiveNavigation::abort(const std::string& reason, const std::string& detail, double now_s) {
  if (done()) return;
  base_.stop(reason == "emergency stop");
  endGoal("failed", reason, detail, now_s);
  current_ = goals_.size();  // the rest: not attempted
}

std::string LiveNavigation::statusText() const {
  char buf[160];
  if (done()) {
    std::snprintf(buf, sizeof buf, "nav done %zu/%zu arrived", arrived(), goals_.size());
    return buf;
  }
  const auto pose = loc_.poseNow();
  std::snprintf(buf, sizeof buf, "goal %zu/%zu %s", current_ + 1, goals_.size(), phase_.c_str());
  std::string s = buf;
  if (pose) {
    std::snprintf(buf, sizeof buf, " %.1f m", distanceTo(*pose, goals_[current_].goal));
    s += buf;
  }
  return s;
}

common::Json LiveNavigation::report() const {
  using common::Json;
  Json j = Json::object();
  Json goals = Json::array();
  for (const auto& g : goals_) {
    Json o = Json::object();
    o["goal"] = g.goal.origin;
    o["x"] = g.goal.x;
    o["y"] = g.goal.y;
    o["yaw_deg"] = g.goal.yaw_rad ? Json(*g.goal.yaw_rad * 180 / M_PI) : Json();
    o["outcome"] = g.outcome;
    o["reason"] = g.reason;
    o["detail"] = g.detail;
    o["time_s"] = g.time_s;
    o["path_length_m"] = g.path_length_m;
    o["optimal_length_m"] = g.optimal_length_m ? Json(*g.optimal_length_m) : Json();
    o["path_ratio"] = g.optimal_length_m && *g.optimal_length_m > 0 && g.outcome == "arrived"
                          ? Json(g.path_length_m / *g.optimal_length_m)
                          : Json();
    o["final_error_m"] = g.final_error_m;
    o["true_final_error_m"] = g.true_final_error_m ? Json(*g.true_final_error_m) : Json();
    o["plans"] = g.plans;
    o["recoveries"] = g.recoveries;
    goals.push(o);
  }
  j["goals"] = goals;
  j["arrived"] = arrived();
  j["goal_count"] = goals_.size();
  j["control_period_s"] = period_s_;
  j["navigator_cycles"] = timings_.cycles;
  j["navigator_cpu_ms_mean"] = timings_.cpuMsMean();
  j["navigator_cpu_ms_max"] = timings_.cpu_ms_max;
  j["localizer_cpu_ms_mean"] = loc_.stats().cpuMsMean();
  j["localizer_cpu_ms_max"] = loc_.stats().cpu_ms_max;
  if (truth_) {
    Json t = Json::object();
    t["true_path_length_m"] = true_path_m_;
    t["min_clearance_m"] = min_clearance_m_ < 1e8 ? min_clearance_m_ : -1.0;
    t["collisions"] = collisions_;
    t["localization_error_mean_m"] = loc_error_samples_ ? loc_error_sum_m_ / loc_error_samples_ : 0.0;
    t["localization_error_max_m"] = loc_error_max_m_;
    j["simulated_base"] = t;
  }
  return j;
}

}  // namespace slamnav::live
