// Planning-time and path-length comparison, one table row per query.
#include "PlannerBench.h"

#include <cstdio>
#include <deque>
#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/nav/planners/PlannerSimple2D.h>
#include <sstream>

#include "slamnav/common/ThreadCpuClock.h"
#include "slamnav/planning/AStarPlanner.h"
#include "slamnav/planning/InflationLayer.h"
#include "slamnav/planning/MrptGridAdapter.h"
#include "slamnav/planning/PathSmoother.h"

namespace slamnav::bench {

namespace {
struct Stopwatch {
  double t0 = common::threadCpuMs();
  double ms() const { return common::threadCpuMs() - t0; }
};

double polylineLength(const std::deque<mrpt::math::TPoint2D>& p) {
  double l = 0;
  for (std::size_t i = 1; i < p.size(); ++i) l += std::hypot(p[i].x - p[i - 1].x, p[i].y - p[i - 1].y);
  return l;
}

struct Row {
  double ours_ms = 0, smooth_ms = 0, mrpt_ms = 0;
  double ours_len = 0, ref_len = 0, mrpt_len = 0;
  std::uint64_t expansions = 0;
  bool mrpt_found = false;
};

Row runQuery(const planning::Costmap& cm, const mrpt::maps::COccupancyGridMap2D& mrpt_map,
             const mrpt::nav::PlannerSimple2D& peer, const Eigen::Vector2d& s, const Eigen::Vector2d& t) {
  Row row;
  planning::AStarParams params;  // defaults (cost-aware), no time budget
  params.timeout_ms = 0;
  planning::AStarPlanner ours(params);
  ours.plan(cm, s, t);          // warm the buffers once (allocation is not planning)
  Stopwatch sw;
  const planning::PlanResult r = ours.plan(cm, s, t);
  row.ours_ms = sw.ms();
  row.expansions = r.expansions;
  sw = Stopwatch();
  const planning::SmoothedPath sm = smoothPath(r.points, cm, planning::PathSmootherParams{});
  row.smooth_ms = sw.ms();
  row.ours_len = sm.length_m;
  // Reference "optimal": geometric shortest 8-connected path, any-angle shortcut.
  planning::AStarParams shortest;
  shortest.cost_weight = 0;
  shortest.timeout_ms = 0;  // the reference must not time out on a loaded machine
  planning::PathSmootherParams sp0;
  sp0.cost_weight = 0;
  row.ref_len = smoothPath(planning::AStarPlanner(shortest).plan(cm, s, t).points, cm, sp0).length_m;
  std::deque<mrpt::math::TPoint2D> path;
  bool not_found = true;
  sw = Stopwatch();
  peer.computePath(mrpt_map, mrpt::poses::CPose2D(s.x(), s.y(), 0), mrpt::poses::CPose2D(t.x(), t.y(), 0), path,
                   not_found);
  row.mrpt_ms = sw.ms();
  row.mrpt_found = !not_found;
  row.mrpt_len = polylineLength(path);
  return row;
}

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}
}  // namespace

std::string runPlannerBench(const std::vector<NamedMap>& maps, double robot_radius_m) {
  std::ostringstream md;
  md << "| map | query | A* CPU ms | smooth ms | PlannerSimple2D CPU ms | speed-up (PlannerSimple2D / ours) | A* expansions | length ours / optimal |"
        " length PlannerSimple2D / optimal | optimal m |\n|---|---|---|---|---|---|---|---|---|---|\n";
  const planning::Footprint fp = planning::Footprint::circle(robot_radius_m);
  for (const NamedMap& m : maps) {
    Stopwatch sw;
    const planning::Costmap cm = buildStaticCostmap(m.grid, fp, planning::InflationParams{});
    const double build_ms = sw.ms();
    mrpt::maps::COccupancyGridMap2D mrpt_map;
    planning::toMrpt(m.grid, mrpt_map);
    mrpt::nav::PlannerSimple2D peer;
    peer.robotRadius = static_cast<float>(robot_radius_m);
    peer.minStepInReturnedPath = static_cast<float>(m.grid.geometry.resolution_m);
    double sum_ours = 0, sum_mrpt = 0;
    int both = 0;  // queries both planners solved: the aggregate compares like with like
    for (std::size_t q = 0; q < m.queries.size(); ++q) {
      const Row r = runQuery(cm, mrpt_map, peer, m.queries[q].first, m.queries[q].second);
      std::fprintf(stderr, "[bench] %s q%zu: ours %.1f ms, mrpt %.1f ms\n", m.name.c_str(), q, r.ours_ms, r.mrpt_ms);
      if (r.mrpt_found) sum_ours += r.ours_ms + r.smooth_ms, sum_mrpt += r.mrpt_ms, ++both;
      md << "| " << m.name << " | " << q << " | " << fmt("%.1f", r.ours_ms) << " | " << fmt("%.1f", r.smooth_ms)
         << " | " << fmt("%.1f", r.mrpt_ms) << (r.mrpt_found ? "" : " (not found)") << " | "
         << fmt("%.1f×", r.mrpt_ms / (r.ours_ms + r.smooth_ms)) << " | " << r.expansions << " | "
         << fmt("%.3f", r.ours_len / r.ref_len) << " | " << (r.mrpt_found ? fmt("%.3f", r.mrpt_len / r.ref_len) : "—") << " | "
         << fmt("%.1f", r.ref_len) << " |\n";
    }
    md << "| " << m.name << " | **sum over the " << both << " queries both solved** | " << fmt("%.0f", sum_ours)
       << " (+ costmap build " << fmt("%.0f", build_ms) << " once per map) | | " << fmt("%.0f", sum_mrpt) << " | **" << fmt("%.1f×", sum_mrpt / sum_ours) << "** (with build: "
       << fmt("%.1f×", sum_mrpt / (sum_ours + build_ms)) << ") | | | | |\n";
  }
  return md.str();
}

}  // namespace slamnav::bench
