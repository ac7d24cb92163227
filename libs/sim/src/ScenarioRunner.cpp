#include "slamnav/sim/ScenarioRunner.h"

#include <mrpt/core/Clock.h>
#include <mrpt/maps/COccupancyGridMap2D.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "PathImage.h"
#include "RunRecorder.h"
#include "slamnav/common/AtomicFile.h"
#include "slamnav/common/Json.h"
#include "slamnav/common/ThreadCpuClock.h"
#include "slamnav/sim/OptimalPath.h"

namespace slamnav::sim {

std::optional<double> RunResult::pathRatio() const {
  if (!optimal_length_m || *optimal_length_m <= 0) return std::nullopt;
  return path_length_m / *optimal_length_m;
}

namespace {

// The simulated world: the prior map with the scenario's unmapped boxes drawn
// in (the navigator and the localizer keep the prior map).
WorldMap withUnmapped(const WorldMap& prior, const UnmappedParams& u) {
  if (u.boxes.empty()) return prior;
  auto grid = std::make_shared<mrpt::maps::COccupancyGridMap2D>(prior.grid());
  for (size_t i = 0; i + 3 < u.boxes.size(); i += 4)
    for (int cy = std::max(0, grid->y2idx(u.boxes[i + 1])); cy <= std::min(prior.sizeY() - 1, grid->y2idx(u.boxes[i + 3])); ++cy)
      for (int cx = std::max(0, grid->x2idx(u.boxes[i])); cx <= std::min(prior.sizeX() - 1, grid->x2idx(u.boxes[i + 2])); ++cx)
        grid->setCell(cx, cy, 0.0f);
  return WorldMap(grid);
}

// The map with the doors closed at time t drawn in (every door when t < 0):
// the static reference route is the one a robot that knew the doors would close could take.
WorldMap withClosedDoors(const WorldMap& world, const Scenario& s, double t_s = -1) {
  std::shared_ptr<mrpt::maps::COccupancyGridMap2D> grid;
  for (const auto& [name, p] : s.obstacles) {
    if (p.type != "door" || (t_s >= 0 && p.appear_s > t_s)) continue;
    if (!grid) grid = std::make_shared<mrpt::maps::COccupancyGridMap2D>(world.grid());
    for (int cy = std::max(0, grid->y2idx(p.rect[1])); cy <= std::min(world.sizeY() - 1, grid->y2idx(p.rect[3])); ++cy)
      for (int cx = std::max(0, grid->x2idx(p.rect[0])); cx <= std::min(world.sizeX() - 1, grid->x2idx(p.rect[2])); ++cx)
        grid->setCell(cx, cy, 0.0f);
  }
  return grid ? WorldMap(grid) : world;
}

// The shortest route from `from` through goals[first_goal..] on `world`, inflated by the inscribed radius.
std::optional<OptimalPath> routeThrough(const WorldMap& world, const Scenario& s, Eigen::Vector2d from,
                                        size_t first_goal, double snap_start_m = 0) {
  const auto distance = obstacleDistance(world);
  const Shape2 body = s.robot.shape();
  const double radius = body.isCircle() ? body.radius() : -body.signedDistance({0, 0});
  OptimalPath total;
  const auto goals = s.goals();
  for (size_t i = first_goal; i < goals.size(); ++i) {
    const auto& g = goals[i];
    const auto leg = shortestGridPath(world, distance, radius, from, {g.x, g.y}, i == first_goal ? snap_start_m : 0.0);
    if (!leg) return std::nullopt;
    total.length_m += leg->length_m;
    total.cells.insert(total.cells.end(), leg->cells.begin(), leg->cells.end());
    from = {g.x, g.y};
  }
  return total;
}

// Start -> goal 1 -> goal 2 ... with every door closed (the old, event-blind reference).
std::optional<OptimalPath> referencePath(const WorldMap& world, const Scenario& s) {
  return routeThrough(withClosedDoors(world, s), s, s.T_world_start().translation(), 0);
}

// An instant the world or the robot changed under the navigator: a door
// closing (appear_s > 0) or a kidnapping. The optimal length given the events
// restarts from the last one.
struct EventMark {
  double t_s = 0;
  std::string what;
  Eigen::Vector2d at;       ///< ground-truth position just after the event
  double driven_m = 0;      ///< ground-truth distance driven until then
  size_t goals_reached = 0;
};

// The MRPT clock runs on simulated time for the duration of a run.
struct SimulatedClock {
  explicit SimulatedClock(double stamp_s) {
    mrpt::Clock::setSimulatedTime(mrpt::Clock::fromDouble(stamp_s));
    mrpt::Clock::setActiveClock(mrpt::Clock::Simulated);
  }
  ~SimulatedClock() { mrpt::Clock::setActiveClock(mrpt::Clock::Realtime); }
  void set(double stamp_s) const { mrpt::Clock::setSimulatedTime(mrpt::Clock::fromDouble(stamp_s)); }
};

// Everything measured while the run goes on.
struct RunMeter {
  RunResult result;
  PathDrawing drawing;
  bool touching = false;
  double cpu_total_ms = 0;
  // "stamp x y yaw" lines: ground truth, odometry, the pose the navigator was given.
  std::ostringstream truth_txt, odometry_txt, reported_txt;
  std::vector<NavEvent> events;  ///< the runner's own (kidnapping, localization)
  std::vector<EventMark> marks;  ///< doors closing and kidnappings, in time order
  std::vector<NavGoal> goals;    ///< of the scenario, in order
  size_t goals_reached = 0;      ///< ground truth came within the tolerance of each, in order

  /// The robot was carried elsewhere: the jump is not driven distance.
  void teleported(const common::Pose2& T) { drawing.driven.push_back(T.translation()); }
  void mark(const Simulator& sim, const std::string& what) {
    marks.push_back({sim.time(), what, sim.robot().T_world_base().translation(), result.path_length_m, goals_reached});
  }

  void sample(const Simulator& sim, const SimRobotInterface& robot, double dt_s) {
    const auto& T = sim.robot().T_world_base();
    const auto line = [&](std::ostringstream& o, const common::Pose2& p) {
      char b[128];
      std::snprintf(b, sizeof b, "%.3f %.4f %.4f %.5f\n", sim.stamp(), p.x, p.y, p.yaw);
      o << b;
    };
    line(truth_txt, T);
    line(odometry_txt, sim.robot().T_odom_base());
    line(reported_txt, robot.lastReportedPose());
    if (!drawing.driven.empty()) result.path_length_m += (T.translation() - drawing.driven.back()).norm();
    drawing.driven.push_back(T.translation());
    if (goals_reached < goals.size() &&
        (T.translation() - Eigen::Vector2d(goals[goals_reached].x, goals[goals_reached].y)).norm() <=
            goals[goals_reached].tolerance_m)
      ++goals_reached;
    drawing.believed.push_back(robot.lastReportedPose().translation());
    const Eigen::Vector2d pose_error = robot.lastReportedPose().translation() - robot.truthAtLastReport().translation();
    result.max_pose_error_m = std::max(result.max_pose_error_m, pose_error.norm());
    const Clearance c = sim.clearance();
    result.min_clearance_m = std::min(result.min_clearance_m, c.min());
    if (c.in_collision) {
      result.time_in_collision_s += dt_s;
      if (!touching) {
        ++result.collisions;
        drawing.collisions.push_back(T.translation());
      }
    }
    touching = c.in_collision;
  }
  // The localizer's report of this cycle against ground truth.
  double loc_cpu_total_ms = 0, loc_error_sum_m = 0, loc_confidence_sum = 0;
  int loc_samples = 0, loc_valid = 0;
  void localization(const Simulator& sim, const SimRobotInterface& robot, double cpu_ms, double dt_s) {
    auto& L = result.localization;
    const LocalizationReport& r = robot.localization();
    L.used = true;
    ++loc_samples;
    loc_cpu_total_ms += cpu_ms;
    L.cpu_ms_max = std::max(L.cpu_ms_max, cpu_ms);
    L.lost_events += r.lost_event;
    L.relocalizations += r.relocalized;
    L.relocalization_failures += !r.relocalization_failure.empty();
    loc_confidence_sum += r.confidence;
    L.confidence_min = std::min(L.confidence_min, r.confidence);
    if (!r.valid) {
      L.time_lost_s += dt_s;
      return;
    }
    const auto& T = sim.robot().T_world_base();
    const double e = (r.T_map_base.translation() - T.translation()).norm();
    ++loc_valid;
    loc_error_sum_m += e;
    L.error_max_m = std::max(L.error_max_m, e);
    L.yaw_error_max_deg = std::max(L.yaw_error_max_deg, std::abs(common::wrapAngle(r.T_map_base.yaw - T.yaw)) * 180 / M_PI);
  }
  void finishLocalization() {
    auto& L = result.localization;
    if (!L.used) return;
    L.cpu_ms_mean = loc_cpu_total_ms / std::max(1, loc_samples);
    L.confidence_mean = loc_confidence_sum / std::max(1, loc_samples);
    L.error_mean_m = loc_error_sum_m / std::max(1, loc_valid);
  }
  void cycle(double cpu_ms) {
    ++result.cycles;
    cpu_total_ms += cpu_ms;
    result.cpu_ms_max = std::max(result.cpu_ms_max, cpu_ms);
  }
};

// Outcome of the run as judged against ground truth and the scenario's expectation.
void judge(RunResult& r, const NavStatus& status, const Scenario& s, const Simulator& sim) {
  const auto goal = s.goals().back();
  r.final_goal_error_m = (sim.robot().T_world_base().translation() - Eigen::Vector2d(goal.x, goal.y)).norm();
  if (goal.yaw_rad)
    r.final_yaw_error_deg = std::abs(common::wrapAngle(sim.robot().T_world_base().yaw - *goal.yaw_rad)) * 180 / M_PI;
  if (status.state == NavState::Arrived) {
    // The navigator judges arrival on the pose it is given; allow for its error.
    const double slack = s.scenario.goal_tolerance_m + 0.25;
    const double yaw_slack_deg = s.scenario.goal_yaw_tolerance_deg + 5;
    const bool heading_ok = !goal.yaw_rad || r.final_yaw_error_deg <= yaw_slack_deg;
    r.outcome = r.final_goal_error_m <= slack && heading_ok ? "arrived" : "failed";
    char why[128];
    std::snprintf(why, sizeof why, "reported arrival %.2f m / %.1f deg from the goal", r.final_goal_error_m,
                  r.final_yaw_error_deg);
    if (r.outcome == "failed") r.reason = why;
  } else if (status.state == NavState::Failed) {
    r.outcome = "failed";
    r.reason = status.reason;
  } else {
    r.outcome = "timeout";
    r.reason = "time limit " + std::to_string(static_cast<int>(s.scenario.time_limit_s)) + " s";
  }
  r.expected = s.scenario.expect == "arrive" ? r.outcome == "arrived" : r.outcome == "failed";
}

void writeMetrics(const std::string& path, const RunResult& r) {
  auto j = common::Json::object();
  j["scenario"] = r.scenario;
  j["navigator"] = r.navigator;
  j["outcome"] = r.outcome;
  j["reason"] = r.reason;
  j["expected"] = r.expected;
  j["time_s"] = r.time_s;
  j["path_length_m"] = r.path_length_m;
  j["optimal_length_m"] = r.optimal_length_m ? common::Json(*r.optimal_length_m) : common::Json();
  j["static_optimal_length_m"] = r.static_optimal_length_m ? common::Json(*r.static_optimal_length_m) : common::Json();
  j["optimal_basis"] = r.optimal_basis;
  j["min_clearance_m"] = r.min_clearance_m;
  j["collisions"] = r.collisions;
  j["time_in_collision_s"] = r.time_in_collision_s;
  j["final_goal_error_m"] = r.final_goal_error_m;
  j["max_pose_error_m"] = r.max_pose_error_m;
  j["cpu_ms_mean"] = r.cpu_ms_mean;
  j["cpu_ms_max"] = r.cpu_ms_max;
  j["cycles"] = r.cycles;
  j["final_yaw_error_deg"] = r.final_yaw_error_deg;
  if (r.localization.used) {
    const auto& L = r.localization;
    auto& l = j["localization"] = common::Json::object();
    l["error_mean_m"] = L.error_mean_m;
    l["error_max_m"] = L.error_max_m;
    l["yaw_error_max_deg"] = L.yaw_error_max_deg;
    l["confidence_mean"] = L.confidence_mean;
    l["confidence_min"] = L.confidence_min;
    l["lost_events"] = L.lost_events;
    l["relocalizations"] = L.relocalizations;
    l["relocalization_failures"] = L.relocalization_failures;
    l["time_lost_s"] = L.time_lost_s;
    l["cpu_ms_mean"] = L.cpu_ms_mean;
    l["cpu_ms_max"] = L.cpu_ms_max;
  }
  auto& events = j["events"] = common::Json::array();
  for (const auto& e : r.events) events.push(std::to_string(e.t_s) + " s: " + e.what);
  common::writeFileAtomically(path, j.dump() + "\n");
}

void writeOutputs(const RunOptions& o, const Scenario& s, const WorldMap& world, RunMeter& m) {
  if (o.write_image) writePathImage(o.output_dir + "/path.png", world, m.drawing);
  writeMetrics(o.output_dir + "/metrics.json", m.result);
  const std::string header = "# stamp_s x_m y_m yaw_rad (world frame; odometry in its own drifting frame)\n";
  common::writeFileAtomically(o.output_dir + "/ground_truth.txt", header + m.truth_txt.str());
  common::writeFileAtomically(o.output_dir + "/odometry.txt", header + m.odometry_txt.str());
  common::writeFileAtomically(o.output_dir + "/reported_pose.txt", header + m.reported_txt.str());
  s.effective.save(o.output_dir + "/effective.ini");
}

}  // namespace

namespace {

// The fixed-period loop: sense (scan computed once per step), navigator cycle, physics.
NavStatus drive(const Scenario& s, Simulator& sim, SimRobotInterface& robot, NavigatorUnderTest& nav,
                RunRecorder* rawlog, RunMeter& m) {
  const SimulatedClock clock(sim.stamp());
  NavStatus status;
  const double dt = s.scenario.dt_s;
  const double obstacle_snapshot_s = std::max(dt, s.scenario.time_limit_s / 8);
  bool kidnap_pending = s.kidnap.enabled();
  std::vector<std::pair<double, std::string>> doors;  // closing later than t = 0: events
  for (const auto& [name, p] : s.obstacles)
    if (p.type == "door" && p.appear_s > 0) doors.emplace_back(p.appear_s, name);
  std::sort(doors.begin(), doors.end());
  size_t next_door = 0;
  while (sim.time() < s.scenario.time_limit_s) {
    clock.set(sim.stamp());
    for (; next_door < doors.size() && sim.time() + 1e-9 >= doors[next_door].first; ++next_door)
      m.mark(sim, "door " + doors[next_door].second + " closed");
    if (kidnap_pending && sim.time() >= s.kidnap.at_s) {
      kidnap_pending = false;
      sim.teleport(s.kidnap.T_world_to());
      m.teleported(s.kidnap.T_world_to());
      m.mark(sim, "kidnapped");
      m.events.push_back({sim.time(), "kidnapped"});
    }
    sim.scan();
    if (rawlog) rawlog->record(sim);
    if (robot.source() == PoseSource::Localization) {
      const double l0 = common::threadCpuMs();
      robot.updateLocalization();
      m.localization(sim, robot, common::threadCpuMs() - l0, dt);
      const auto& r = robot.localization();
      if (r.lost_event) m.events.push_back({sim.time(), "localization lost"});
      if (r.relocalized) m.events.push_back({sim.time(), "relocalized"});
      if (!r.relocalization_failure.empty())
        m.events.push_back({sim.time(), "relocalization failed: " + r.relocalization_failure});
    }
    const double t0 = common::threadCpuMs();
    status = nav.step();
    m.cycle(common::threadCpuMs() - t0);
    if (std::fmod(sim.time() + 1e-9, obstacle_snapshot_s) < dt)
      for (const auto& shape : sim.obstacleShapesNow()) m.drawing.obstacles.push_back(shape);
    if (status.state != NavState::Running) break;
    sim.step(dt);
    m.sample(sim, robot, dt);
  }
  return status;
}

}  // namespace

namespace {

// The optimal length given the events of the run (see RunResult::optimal_length_m).
void eventAwareOptimum(const Scenario& s, const WorldMap& world, RunMeter& m) {
  RunResult& r = m.result;
  if (m.marks.empty()) {
    const auto ref = routeThrough(withClosedDoors(world, s, 0.0), s, s.T_world_start().translation(), 0);
    if (ref) r.optimal_length_m = ref->length_m, m.drawing.reference = ref->cells;
    r.optimal_basis = "from the start";
    return;
  }
  const EventMark& e = m.marks.back();
  char basis[192];
  std::snprintf(basis, sizeof basis, "%.1f m driven until %s at %.1f s + optimal from (%.2f, %.2f)", e.driven_m,
                e.what.c_str(), e.t_s, e.at.x(), e.at.y());
  r.optimal_basis = basis;
  if (e.goals_reached >= m.goals.size()) {
    r.optimal_length_m = e.driven_m;
    return;
  }
  // A robot touching a wall at the event starts from the nearest cell the inflated map allows.
  const auto ref = routeThrough(withClosedDoors(world, s, e.t_s), s, e.at, e.goals_reached, 1.0);
  if (!ref) return;  // the event left no way to the goal
  r.optimal_length_m = e.driven_m + ref->length_m;
  m.drawing.reference = ref->cells;
}

}  // namespace

RunResult runScenario(const Scenario& s, const NavigatorFactory& factory, const RunOptions& o) {
  // 1. The world and its reference path.
  // The prior map goes to the navigator; the simulated world may hold unmapped clutter.
  const WorldMap prior = WorldMap::load(s.map_path);
  const WorldMap world = withUnmapped(prior, s.unmapped);
  RunMeter m;
  m.result.scenario = s.name;
  m.result.min_clearance_m = Simulator::kClearanceSearchM;
  if (const auto reference = referencePath(world, s)) m.result.static_optimal_length_m = reference->length_m;
  m.goals = s.goals();
  for (const auto& g : m.goals) m.drawing.goals.emplace_back(g.x, g.y);
  // 2. Simulator, robot interface, recorder.
  Simulator sim(world, s.robot, s.odometry, s.lidar, s.movingObstacles(), s.T_world_start());
  SimRobotInterface robot(sim, poseSourceFromName(s.scenario.pose_source), s.localization);
  if (o.localizer) robot.setLocalizer(o.localizer);
  if (!o.output_dir.empty()) common::ensureDirectory(o.output_dir);
  std::unique_ptr<RunRecorder> rawlog;
  if (!o.output_dir.empty() && o.write_rawlog) rawlog = std::make_unique<RunRecorder>(o.output_dir + "/run.rawlog");
  // 3. The navigator under test, then the run.
  auto nav = factory(robot);
  m.result.navigator = nav->name();
  {
    const SimulatedClock clock(sim.stamp());  // navigators may read the clock while starting
    nav->start({s.goals(), &prior, s.robot, s.T_world_start()});
  }
  const NavStatus status = drive(s, sim, robot, *nav, rawlog.get(), m);
  eventAwareOptimum(s, world, m);
  // 4. Judge and write.
  m.result.time_s = sim.time();
  m.result.cpu_ms_mean = m.result.cycles ? m.cpu_total_ms / m.result.cycles : 0;
  m.finishLocalization();
  m.result.events = robot.events();
  m.result.events.insert(m.result.events.end(), m.events.begin(), m.events.end());
  std::stable_sort(m.result.events.begin(), m.result.events.end(),
                   [](const NavEvent& a, const NavEvent& b) { return a.t_s < b.t_s; });
  judge(m.result, status, s, sim);
  if (rawlog) rawlog->commit();
  if (!o.output_dir.empty()) writeOutputs(o, s, world, m);
  return m.result;
}

}  // namespace slamnav::sim
