// DWA cycle time in a closed loop through a 20 m x 20 m office with a live
// 360-beam scan feeding the dynamic layer; times are thread CPU time.
#include "DwaBench.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <vector>

#include "OfficeMap.h"
#include "slamnav/common/ThreadCpuClock.h"
#include "slamnav/control/BackUpRecovery.h"
#include "slamnav/control/CriticParams.h"
#include "slamnav/control/DwaParams.h"
#include "slamnav/control/CollisionChecker.h"
#include "slamnav/control/DwaController.h"
#include "slamnav/control/ProgressChecker.h"
#include "slamnav/planning/AStarPlanner.h"
#include "slamnav/planning/CostmapWindow.h"
#include "slamnav/planning/DynamicLayer.h"
#include "slamnav/planning/InflationLayer.h"
#include "slamnav/planning/PathBlocked.h"
#include "slamnav/planning/PathSmoother.h"

namespace slamnav::bench {

namespace {
// Ideal 360-beam scan of the grid (half-cell ray marching), ranges in metres.
planning::LaserScan2 simulateScan(const planning::OccupancyGrid& g, const common::Pose2& T, double stamp) {
  planning::LaserScan2 s;
  s.T_map_laser = T, s.stamp_s = stamp, s.range_max_m = 10.0;
  s.angle_min_rad = -M_PI, s.angle_increment_rad = 2 * M_PI / 360;
  const double step = 0.5 * g.geometry.resolution_m;
  for (int k = 0; k < 360; ++k) {
    const double a = T.yaw + s.angle_min_rad + k * s.angle_increment_rad;
    float r = std::numeric_limits<float>::infinity();
    for (double d = 0; d < s.range_max_m; d += step) {
      const Eigen::Vector2i c = g.geometry.worldToCell(T.translation() + d * Eigen::Vector2d(std::cos(a), std::sin(a)));
      if (!g.geometry.inBounds(c) || g.at(c.x(), c.y()) >= 50) { r = static_cast<float>(d); break; }
    }
    s.ranges_m.push_back(r);
  }
  return s;
}

Eigen::Vector2d freeNear(const planning::Costmap& cm, const Eigen::Vector2d& p) {
  const Eigen::Vector2i c = cm.geometry.worldToCell(p);
  for (int r = 0; r < 100; ++r)
    for (int dy = -r; dy <= r; ++dy)
      for (int dx = -r; dx <= r; ++dx)
        if (cm.geometry.inBounds(c + Eigen::Vector2i(dx, dy)) && cm.at(c.x() + dx, c.y() + dy) < 100)
          return cm.geometry.cellCenter(c + Eigen::Vector2i(dx, dy));
  return p;
}

double percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(q * v.size()))];
}

struct DwaRun {
  std::vector<double> dwa_ms, layer_ms;
  std::size_t trajectories = 0, contacts = 0, no_legal = 0, replans = 0, recoveries = 0;
  bool arrived = false;
  double seconds = 0;
};

// Drive from one corner room to the opposite one. The controller checks the true
// footprint against raw scan points with a 5 cm margin; the costmap is inflated for
// the circumscribed radius + margin + half a cell, so that paths the planner finds
// are paths the controller accepts (cells are centre-sampled).
DwaRun driveThroughOffice(const planning::Footprint& fp, const control::DwaParams& dwa_params,
                          const control::CriticParams& critics) {
  DwaRun run;
  OfficeMapSpec spec;
  spec.cells = 400;
  const planning::OccupancyGrid static_map = makeOfficeMap(spec);
  const planning::Footprint fp_plan = planning::Footprint::circle(fp.circumscribedRadius() + 0.05 + 0.025);
  const planning::Costmap base = buildStaticCostmap(static_map, fp_plan, {});
  planning::DynamicLayer layer(base, planning::DynamicLayerParams{});
  const Eigen::Vector2d start = freeNear(base, {2.5, 2.5}), goal = freeNear(base, {17.0, 17.0});
  planning::AStarPlanner planner;
  const auto plan = planner.plan(base, start, goal);
  if (!plan.ok()) return run;
  std::vector<Eigen::Vector2d> path = planning::smoothPath(plan.points, base, {}).points;
  // A 0.4 m box the static map does not have, on the route 40 % of the way.
  planning::OccupancyGrid world = static_map;
  const Eigen::Vector2i box = world.geometry.worldToCell(path[path.size() * 2 / 5]);
  for (int y = box.y() - 4; y < box.y() + 4; ++y)
    for (int x = box.x() - 4; x < box.x() + 4; ++x) world.at(x, y) = planning::OccupancyGrid::kOccupied;
  const planning::Costmap truth = buildStaticCostmap(world, fp, {});  // true contact: the real footprint
  control::DwaController dwa(dwa_params, critics, fp);
  common::Pose2 T(start.x(), start.y(), 0.0);
  control::Velocity2 v;
  control::BackUpRecovery backup;
  control::ProgressChecker progress;  // 0.5 m within 10 s
  bool backing_up = false, force_replan = false;
  int k = 0, stuck_cycles = 0;
  for (; k < 3000 && (T.translation() - goal).norm() > 0.25; ++k) {
    const planning::LaserScan2 scan = simulateScan(world, T, 0.1 * k);
    double t0 = common::threadCpuMs();
    layer.addScan(scan);
    // The controller's 8 m rolling window (local costmap) every cycle...
    const planning::Costmap cm = layer.apply(extractWindow(base, T.translation(), 8.0), 0.1 * k);
    run.layer_ms.push_back(common::threadCpuMs() - t0);
    const std::vector<Eigen::Vector2d> pts = planning::echoPoints(scan, common::Pose2());  // laser at the base origin
    // ...and the whole map at 1 Hz for the blocked-path check and replanning.
    if (k % 10 == 0 || force_replan) {
      const planning::Costmap global = layer.apply(base, 0.1 * k);
      if (planning::isPathBlocked(path, global, control::closestPathIndex(path, T.translation()))) {
        const auto again = planner.plan(global, T.translation(), goal);
        if (again.ok()) path = planning::smoothPath(again.points, global, {}).points, ++run.replans;
      }
      force_replan = false;
    }
    if (backing_up) {  // recovery in progress (what the navigator will do): back up, then replan
      const control::RecoveryStep step = backup.step(T, v, 0.1 * k, control::CollisionChecker(cm, fp, T, pts, 0.05));
      v = step.status == control::RecoveryStatus::Running ? step.cmd : control::Velocity2{};
      backing_up = step.status == control::RecoveryStatus::Running;
      force_replan = !backing_up;
      T = control::rollout(T, v, 0.1, 0.1).poses.back();
      continue;
    }
    t0 = common::threadCpuMs();
    const control::ControlResult r = dwa.computeCommand({T, v, path, cm, pts});
    run.dwa_ms.push_back(common::threadCpuMs() - t0);
    run.trajectories += r.evaluated;
    run.no_legal += r.status != control::ControlStatus::Ok;
    stuck_cycles = r.status == control::ControlStatus::Ok ? 0 : stuck_cycles + 1;
    if (stuck_cycles >= 10 || !progress.update(T, 0.1 * k)) {  // no way out, or a local minimum
      backup.start(T, 0.1 * k), backing_up = true, stuck_cycles = 0, ++run.recoveries;
      progress.reset();
    }
    v = r.cmd;
    T = control::rollout(T, v, 0.1, 0.1).poses.back();
    run.contacts += control::CollisionChecker(truth, fp, T, {}, 0.0).collides(T);
  }
  run.arrived = (T.translation() - goal).norm() <= 0.25;
  run.seconds = 0.1 * k;
  return run;
}

std::string row(const char* label, const DwaRun& r) {
  if (r.dwa_ms.empty()) return std::string("| ") + label + " | no path | | | | | | | | | | | |\n";
  double mean = 0, lmean = 0;
  for (double x : r.dwa_ms) mean += x / r.dwa_ms.size();
  for (double x : r.layer_ms) lmean += x / r.layer_ms.size();
  char line[512];
  std::snprintf(line, sizeof line, "| %s | %zu | %zu | %.3f | %.3f | %.3f | %.3f | %.3f | %zu | %zu | %zu | %zu | %s in %.1f s |\n",
                label, r.dwa_ms.size(), r.trajectories / r.dwa_ms.size(), mean, percentile(r.dwa_ms, 0.5),
                percentile(r.dwa_ms, 0.99), percentile(r.dwa_ms, 1.0), lmean, r.no_legal, r.recoveries, r.replans, r.contacts,
                r.arrived ? "yes" : "no", r.seconds);
  return line;
}
}  // namespace

std::string runDwaBench(const control::DwaParams& shipped, const control::CriticParams& shipped_critics) {
  std::ostringstream md;
  char settings[160];
  std::snprintf(settings, sizeof settings, "%.0f s rollouts × %d × %d samples, %.1f m/s, %.0f rad/s", shipped.sim_time_s,
                shipped.v_samples, shipped.w_samples, shipped.max_v_mps, shipped.max_w_radps);
  md << "### Local controller: DWA cycle (slamnav), closed loop with the dynamic layer\n\n"
        "20 m × 20 m office (400 × 400 cells), 360-beam simulated scan (raw-scan check on every rollout pose), a 0.4 m "
        "box missing from the static map on the route (seen by the scan → dynamic layer → `isPathBlocked` at 1 Hz → A* "
        "replan on the live costmap). Two settings in the same run: the seed's (0.5 m/s, 1 rad/s, 0.8 m/s², 2 rad/s², "
        "3 s rollouts at 0.1 s, 11 × 22 samples, default critics) and the shipped `[dwa]` + `[critics]` of "
        "`ini/navigate.ini` ("
     << settings
     << "; the navigator replaces the limits by the scenario robot's). The controller works on an 8 m rolling window "
        "of the layered costmap; the "
        "rectangle exercises the exact polygon-edge checks. Thread CPU time per cycle; replanning is not in the DWA "
        "column; contacts are counted against the true world with the true footprint. After 10 cycles without a legal "
        "rollout, or no progress (`ProgressChecker`: 0.5 m in 10 s), the loop backs up 0.3 m (`BackUpRecovery`) and "
        "replans, as the navigator will. Planner and controller share one costmap, inflated for "
        "the circumscribed radius + 7.5 cm; the controller checks the true footprint (exact polygon edges only where the "
        "costmap says an obstacle may be within the circumscribed radius).\n\n"
        "| settings | footprint | cycles | rollouts / cycle | DWA mean ms | p50 | p99 | max | local costmap (scan into "
        "layer + 8 m window) mean ms | cycles without a legal rollout | back-up recoveries | replans | contacts | arrived |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  const planning::Footprint rect =
      planning::Footprint::polygon({{0.3, 0.225}, {-0.3, 0.225}, {-0.3, -0.225}, {0.3, -0.225}});
  for (int which = 0; which < 2; ++which) {
    const control::DwaParams p = which == 0 ? control::DwaParams{} : shipped;
    const control::CriticParams c = which == 0 ? control::CriticParams{} : shipped_critics;
    const std::string label = which == 0 ? "| seed (3 s × 11 × 22) " : "| shipped (" + std::string(settings) + ") ";
    md << label << row("circle r 0.25 m", driveThroughOffice(planning::Footprint::circle(0.25), p, c));
    md << label << row("rectangle 0.60 × 0.45 m", driveThroughOffice(rect, p, c));
  }
  return md.str();
}

}  // namespace slamnav::bench
