// Benchmark: our A* vs mrpt::nav::PlannerSimple2D (time, path length) on a
// 2000 x 2000 office maze drawn by us and MRPT's Malaga campus grid map, and
// the DWA control cycle. Writes the "planning" section of docs/benchmarks.md.
//
//   bench_planning [--no-write]          run, print, update docs/benchmarks.md
//   bench_planning --export-maps DIR     write the generated maps as ROS PNG+YAML
#include <cstdio>
#include <cstring>
#include <mrpt/io/CFileGZInputStream.h>
#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/serialization/CArchive.h>
#include <sstream>

#include "DwaBench.h"
#include "slamnav/config/Loader.h"
#include "slamnav/navigation/NavigatorParams.h"
#include "MapExport.h"
#include "OfficeMap.h"
#include "PlannerBench.h"
#include "slamnav/common/MarkedSection.h"
#include "slamnav/planning/AStarPlanner.h"
#include "slamnav/planning/InflationLayer.h"
#include "slamnav/planning/MrptGridAdapter.h"

using namespace slamnav;

namespace {
constexpr double kRobotRadius = 0.3;

// Nearest cell (spiral-free search along rows) whose cost allows the robot there.
Eigen::Vector2d freeNear(const planning::Costmap& cm, const Eigen::Vector2d& p) {
  const Eigen::Vector2i c = cm.geometry.worldToCell(p);
  for (int r = 0; r < 200; ++r)
    for (int dy = -r; dy <= r; ++dy)
      for (int dx = -r; dx <= r; ++dx) {
        const Eigen::Vector2i q = c + Eigen::Vector2i(dx, dy);
        if (cm.geometry.inBounds(q) && cm.at(q.x(), q.y()) < 128) return cm.geometry.cellCenter(q);
      }
  return p;
}

bench::NamedMap officeMap() {
  bench::NamedMap m{"office maze 2000×2000 (ours)", bench::makeOfficeMap({}), {}};
  const planning::Costmap cm = buildStaticCostmap(m.grid, planning::Footprint::circle(kRobotRadius), {});
  const auto room = [&](int rx, int ry) { return freeNear(cm, {rx * 10.0 + 5.0, ry * 10.0 + 5.0}); };
  m.queries = {{room(0, 0), room(9, 9)}, {room(9, 0), room(0, 9)}, {room(0, 5), room(9, 4)},
               {room(4, 0), room(5, 9)}, {room(2, 2), room(6, 7)}};
  return m;
}

bench::NamedMap malagaMap() {
  const std::string path = std::string(SLAMNAV_MRPT_DATASETS) + "/2006-MalagaCampus.gridmap.gz";
  mrpt::maps::COccupancyGridMap2D mrpt_map;
  mrpt::io::CFileGZInputStream in(path);
  mrpt::serialization::archiveFrom(in) >> mrpt_map;
  bench::NamedMap m{"", planning::fromMrpt(mrpt_map), {}};
  const auto& g = m.grid.geometry;
  m.name = "Malaga campus " + std::to_string(g.width) + "×" + std::to_string(g.height) + " (MRPT dataset)";
  const planning::Costmap cm = buildStaticCostmap(m.grid, planning::Footprint::circle(kRobotRadius), {});
  // Far-apart reachable pairs from a fixed pseudo-random sequence.
  std::uint64_t s = 7;
  const auto rnd = [&] { return double((s = s * 6364136223846793005ull + 1442695040888963407ull) >> 11) / 9007199254740992.0; };
  planning::AStarPlanner probe;
  while (m.queries.size() < 4) {
    const Eigen::Vector2d a(g.origin_x_m + rnd() * g.width * g.resolution_m, g.origin_y_m + rnd() * g.height * g.resolution_m);
    const Eigen::Vector2d b(g.origin_x_m + rnd() * g.width * g.resolution_m, g.origin_y_m + rnd() * g.height * g.resolution_m);
    if (cm.costAt(a) >= 128 || cm.costAt(b) >= 128 || (a - b).norm() < 0.4 * g.width * g.resolution_m) continue;
    if (probe.plan(cm, a, b).ok()) m.queries.push_back({a, b});
  }
  return m;
}
}  // namespace

int main(int argc, char** argv) {
  if (argc > 2 && std::strcmp(argv[1], "--export-maps") == 0) {
    bench::writeRosMap(bench::makeOfficeMap({}), std::string(argv[2]) + "/office_maze_2000");
    bench::OfficeMapSpec small;
    small.cells = 400;
    bench::writeRosMap(bench::makeOfficeMap(small), std::string(argv[2]) + "/office_maze_400");
    return 0;
  }
  const bool write = !(argc > 1 && std::strcmp(argv[1], "--no-write") == 0);
  std::ostringstream md;
  md << "### Global planner: A* (slamnav) vs `mrpt::nav::PlannerSimple2D` — one run, same maps, same machine\n\n"
        "Reproduce: `cmake --build build --target bench_planning && build/bin/bench_planning`.\n"
        "Circular robot r = 0.3 m for both (PlannerSimple2D `robotRadius` = 0.3, `minStepInReturnedPath` = one cell).\n"
        "Ours: cost-aware A* (default cost_weight 1, inflation 1 m, scaling 3/m) + smoothing; PlannerSimple2D's time includes its own\n"
        "obstacle growing, so our one-off costmap build is listed separately and in the \"with build\" ratio.\n"
        "\"optimal\" = geometric shortest 8-connected path (A* cost_weight 0) after any-angle shortcutting.\n"
        "Times are thread CPU time (the 2-core machine is shared while benchmarks run; wall time is noisier).\n"
        "The office maze is generated deterministically (`tests/bench/planning/OfficeMap.cpp`, also exported to\n"
        "`maps/office_maze_2000.png`); Malaga is `2006-MalagaCampus.gridmap.gz` from mrpt-common, queries drawn\n"
        "from a fixed pseudo-random sequence among far-apart reachable pairs.\n\n";
  md << bench::runPlannerBench({officeMap(), malagaMap()}, kRobotRadius) << "\n";
  md << "Reading it: PlannerSimple2D is a bidirectional wavefront updated in place during raster sweeps, so in\n"
        "open space a wave crosses the map in a few sweeps, while every door of a maze costs it more sweeps; it\n"
        "is not exact (its path lengths are 3–53 % over the optimum) and it grows obstacles by a square\n"
        "ceil(r / resolution), which closed Malaga query 3. Our A* is exact on its cost model (unit test against\n"
        "Dijkstra) and cost-aware; on the mostly-open, mostly-unknown Malaga map it is slower on 2 of 4 queries.\n\n";
  config::Loader nav_ini(config::IniFile::load(std::string(SLAMNAV_SOURCE_DIR) + "/ini/navigate.ini"));
  const navigation::NavigatorConfig nav = navigation::loadNavigatorConfig(nav_ini);
  md << bench::runDwaBench(nav.dwa, nav.critics) << "\n";
  std::printf("%s", md.str().c_str());
  if (write) common::replaceMarkedSection(std::string(SLAMNAV_SOURCE_DIR) + "/docs/benchmarks.md", "planning", md.str());
  return 0;
}
