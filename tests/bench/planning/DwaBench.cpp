// DWA cycle time in a closed loop through a 20 m x 20 m office with a live
// 360-beam scan feeding the dynamic layer; times are thread CPU time.
#include "DwaBench.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <sstream>
#include <vector>

#include "OfficeMap.h"
#include "slamnav/control/DwaController.h"
#include "slamnav/planning/AStarPlanner.h"
#include "slamnav/planning/CostmapWindow.h"
#include "slamnav/planning/DynamicLayer.h"
#include "slamnav/planning/InflationLayer.h"
#include "slamnav/planning/PathBlocked.h"
#include "slamnav/planning/PathSmoother.h"

namespace slamnav::bench {

namespace {
double cpuMs() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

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
}  // namespace

std::string runDwaBench() {
  OfficeMapSpec spec;
  spec.cells = 400;
  const planning::OccupancyGrid static_map = makeOfficeMap(spec);
  // The controller checks the true footprint (r = 0.25 m) against raw scan points with a
  // 5 cm margin; the costmap is inflated for r + margin + half a cell, so that paths the
  // planner finds are paths the controller accepts (cells are centre-sampled).
  const planning::Footprint fp = planning::Footprint::circle(0.25);
  const planning::Footprint fp_padded = planning::Footprint::circle(0.25 + 0.05 + 0.025);
  const planning::Costmap base = buildStaticCostmap(static_map, fp_padded, {});
  planning::DynamicLayer layer(base, planning::DynamicLayerParams{});
  const Eigen::Vector2d start = freeNear(base, {2.5, 2.5}), goal = freeNear(base, {17.0, 17.0});
  planning::AStarPlanner planner;
  const auto plan = planner.plan(base, start, goal);
  if (!plan.ok()) return "DWA bench: no path (" + planning::toString(plan.status) + ")\n";
  std::vector<Eigen::Vector2d> path = planning::smoothPath(plan.points, base, {}).points;
  // A 0.4 m box the static map does not have, on the route 40 % of the way.
  planning::OccupancyGrid world = static_map;
  const Eigen::Vector2i box = world.geometry.worldToCell(path[path.size() * 2 / 5]);
  for (int y = box.y() - 4; y < box.y() + 4; ++y)
    for (int x = box.x() - 4; x < box.x() + 4; ++x) world.at(x, y) = planning::OccupancyGrid::kOccupied;
  const planning::Costmap truth = buildStaticCostmap(world, fp, {});  // true contact: r = 0.25 m
  control::DwaController dwa({}, {}, fp);
  common::Pose2 T(start.x(), start.y(), 0.0);
  control::Velocity2 v;
  std::vector<double> dwa_ms, layer_ms;
  std::size_t trajectories = 0, contacts = 0, no_legal = 0, replans = 0;
  int k = 0;
  for (; k < 3000 && (T.translation() - goal).norm() > 0.25; ++k) {
    const planning::LaserScan2 scan = simulateScan(world, T, 0.1 * k);
    double t0 = cpuMs();
    layer.addScan(scan);
    // The controller's 8 m rolling window (local costmap) every cycle...
    const planning::Costmap cm = layer.apply(extractWindow(base, T.translation(), 8.0), 0.1 * k);
    layer_ms.push_back(cpuMs() - t0);
    const std::vector<Eigen::Vector2d> pts = planning::echoPoints(scan, common::Pose2());  // laser at the base origin
    // ...and the whole map at 1 Hz for the blocked-path check and replanning.
    if (k % 10 == 0) {
      const planning::Costmap global = layer.apply(base, 0.1 * k);
      if (planning::isPathBlocked(path, global, control::closestPathIndex(path, T.translation()))) {
        const auto again = planner.plan(global, T.translation(), goal);
        if (again.ok()) path = planning::smoothPath(again.points, global, {}).points, ++replans;
      }
    }
    t0 = cpuMs();
    const control::ControlResult r = dwa.computeCommand({T, v, path, cm, pts});
    dwa_ms.push_back(cpuMs() - t0);
    trajectories += r.evaluated;
    no_legal += r.status != control::ControlStatus::Ok;
    v = r.cmd;
    T = control::rollout(T, v, 0.1, 0.1).poses.back();
    contacts += truth.costAt(T.translation()) >= planning::cost::kInscribed;
  }
  std::ostringstream md;
  char line[512];
  md << "### Local controller: DWA cycle (slamnav), closed loop with the dynamic layer\n\n"
        "20 m × 20 m office (400 × 400 cells), circular robot r = 0.25 m, seed limits (0.5 m/s, 1 rad/s, 0.8 m/s², "
        "2 rad/s²), 3 s rollouts at 0.1 s, 11 × 22 samples per cycle, 360-beam simulated scan (raw-scan check on every "
        "rollout pose), a 0.4 m box missing from the static map on the route (seen by the scan → dynamic layer → `isPathBlocked` at 1 Hz → A* replan on the live costmap). The controller works on an 8 m rolling window of the layered costmap. Thread CPU time per cycle; replanning is not in the DWA column.\n\n"
        "| cycles | rollouts / cycle | DWA mean ms | p50 | p99 | max | local costmap (scan into layer + 8 m window) mean ms | "
        "cycles without a legal rollout | replans | contacts | arrived |\n|---|---|---|---|---|---|---|---|---|---|---|\n";
  double mean = 0, lmean = 0;
  for (double x : dwa_ms) mean += x / dwa_ms.size();
  for (double x : layer_ms) lmean += x / layer_ms.size();
  std::snprintf(line, sizeof line, "| %zu | %zu | %.3f | %.3f | %.3f | %.3f | %.3f | %zu | %zu | %zu | %s in %.1f s |\n",
                dwa_ms.size(), trajectories / std::max<std::size_t>(1, dwa_ms.size()), mean, percentile(dwa_ms, 0.5),
                percentile(dwa_ms, 0.99), percentile(dwa_ms, 1.0), lmean, no_legal, replans, contacts,
                (T.translation() - goal).norm() <= 0.25 ? "yes" : "no", 0.1 * k);
  md << line;
  return md.str();
}

}  // namespace slamnav::bench
