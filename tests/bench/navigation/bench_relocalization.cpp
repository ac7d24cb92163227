// bench_relocalization [--poses N] [--no-docs]: global relocalization
// (navigation::relocalize) from random poses on the slamnav-made Intel map,
// one best pose per tile (the old search: 1 heading sector, 1 candidate per
// tile) against the shipped multi-candidate search (ini/navigate.ini
// [localizer]), side by side on the same scans. Scans come from the 2D
// simulator's lidar (ray-cast on the map, range noise); the "hard" variants
// narrow the field of view or add unmapped boxes around the robot. Writes the
// <!-- relocalization --> section of docs/benchmarks.md.
#include <mrpt/obs/CObservation2DRangeScan.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "slamnav/common/Error.h"
#include "slamnav/common/MarkedSection.h"
#include "slamnav/common/ThreadCpuClock.h"
#include "slamnav/config/Loader.h"
#include "slamnav/navigation/GlobalRelocalizer.h"
#include "slamnav/navigation/NavigatorParams.h"
#include "slamnav/odometry/ScanConversion.h"
#include "slamnav/odometry/ScanPreprocessor.h"
#include "slamnav/planning/MrptGridAdapter.h"
#include "slamnav/sim/Lidar.h"
#include "slamnav/sim/OptimalPath.h"
#include "slamnav/sim/WorldMap.h"

#include <mrpt/maps/COccupancyGridMap2D.h>

using namespace slamnav;

namespace {

struct Variant {
  std::string name;
  double fov_deg, range_m;
  int boxes;  ///< unmapped 0.6 m boxes dropped 1-4 m around the robot
};

struct Tally {
  int ok = 0, wrong = 0, failed = 0, n = 0;
  double ms_sum = 0, ms_max = 0;
  void add(bool success, bool right, double ms) {
    ++n;
    ok += success && right;
    wrong += success && !right;
    failed += !success;
    ms_sum += ms;
    ms_max = std::max(ms_max, ms);
  }
};

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    int poses = 30;
    bool docs = true;
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      if (a == "--poses" && i + 1 < argc) poses = std::max(1, std::atoi(argv[++i]));
      else if (a == "--no-docs") docs = false;
      else throw common::UsageError("usage: bench_relocalization [--poses N] [--no-docs]");
    }
    const std::string src = SLAMNAV_SOURCE_DIR;
    config::Loader ini(config::IniFile::load(src + "/ini/navigate.ini"));
    const navigation::LocalizerParams shipped = navigation::loadNavigatorConfig(ini).localizer;
    navigation::LocalizerParams single = shipped;
    single.reloc_heading_sectors = 1;
    single.reloc_per_tile = 1;
    const sim::WorldMap prior = sim::WorldMap::load(src + "/maps/intel_slamnav.yaml");
    const auto map = std::make_shared<const navigation::LocalizationMap>(planning::fromMrpt(prior.grid()), shipped);
    map->likelihood();  // built once, outside the timings
    // Poses: free cells at least 0.4 m from anything (where a robot can stand), any heading.
    const auto distance = sim::obstacleDistance(prior);
    std::mt19937 rng(7);
    std::vector<common::Pose2> truth;
    while (static_cast<int>(truth.size()) < poses) {
      const int cx = rng() % prior.sizeX(), cy = rng() % prior.sizeY();
      if (distance[cy * prior.sizeX() + cx] < 0.4) continue;
      const Eigen::Vector2d c = prior.cellCenter(cx, cy);
      truth.emplace_back(c.x(), c.y(), std::uniform_real_distribution<double>(-M_PI, M_PI)(rng));
    }
    const std::vector<Variant> variants = {{"270 deg, 15 m (the intel scenarios' lidar)", 270, 15, 0},
                                           {"240 deg, 5.6 m (URG-04LX class)", 240, 5.6, 0},
                                           {"120 deg, 8 m", 120, 8, 0},
                                           {"180 deg, 8 m, 6 unmapped boxes 1-4 m around", 180, 8, 6}};
    std::vector<std::pair<Tally, Tally>> tallies(variants.size());
    for (size_t v = 0; v < variants.size(); ++v) {
      sim::LidarParams lp;
      lp.fov_deg = variants[v].fov_deg;
      lp.beams = static_cast<int>(variants[v].fov_deg) + 1;
      lp.max_range_m = variants[v].range_m;
      sim::Lidar lidar(lp);
      for (size_t i = 0; i < truth.size(); ++i) {
        const common::Pose2& T = truth[i];
        sim::WorldMap world = prior;
        if (variants[v].boxes > 0) {
          auto g = std::make_shared<mrpt::maps::COccupancyGridMap2D>(prior.grid());
          std::mt19937 box_rng(100 + i);
          std::uniform_real_distribution<double> r(1.0, 4.0), a(-M_PI, M_PI);
          for (int b = 0; b < variants[v].boxes; ++b) {
            const double d = r(box_rng), th = a(box_rng);
            const double bx = T.x + d * std::cos(th), by = T.y + d * std::sin(th);
            for (int y = g->y2idx(by - 0.3); y <= g->y2idx(by + 0.3); ++y)
              for (int x = g->x2idx(bx - 0.3); x <= g->x2idx(bx + 0.3); ++x)
                if (x >= 0 && y >= 0 && x < prior.sizeX() && y < prior.sizeY()) g->setCell(x, y, 0.0f);
          }
          world = sim::WorldMap(g);
        }
        const auto obs = lidar.scan(world, T, {}, 1.7e9);
        odometry::PreprocessParams pp;
        pp.min_range_m = shipped.scan_min_range_m;
        pp.max_range_m = shipped.scan_max_range_m;
        pp.voxel_size_m = shipped.scan_voxel_m;
        const odometry::Points2 points = odometry::preprocessScan(odometry::toPolarScan(*obs), pp);
        for (int which = 0; which < 2; ++which) {
          const double t0 = common::threadCpuMs();
          const auto r = navigation::relocalize(points, *map, which == 0 ? single : shipped);
          const double ms = common::threadCpuMs() - t0;
          const bool right = (r.T_map_base.translation() - T.translation()).norm() < 0.3 &&
                             std::abs(common::wrapAngle(r.T_map_base.yaw - T.yaw)) < 5 * M_PI / 180;
          (which == 0 ? tallies[v].first : tallies[v].second).add(r.ok(), right, ms);
          std::printf("%s pose %zu (%.2f %.2f %.0f) %s: %s %s %.0f ms\n", variants[v].name.c_str(), i, T.x, T.y,
                      T.yaw * 180 / M_PI, which == 0 ? "1/tile" : "multi", navigation::toString(r.status).c_str(),
                      r.ok() ? (right ? "right" : "WRONG") : "", ms);
          std::fflush(stdout);
        }
      }
    }
    std::ostringstream o;
    o << "## Navigation: global relocalization on the Intel map\n\n"
      << "Reproduce: `cd build-nav && bin/bench_relocalization --poses " << poses << "` (" << poses
      << " random poses on free space >= 0.4 m from the walls of `maps/intel_slamnav.yaml`, random heading, seed 7; "
         "scan from the 2D simulator's lidar with 1 cm range noise, one beam per degree, decimated as the localizer does). "
         "Both searches run on the same scans in one run: *1 per tile* is the previous search (each 6 m tile's "
         "single best pose over all headings), *multi* the shipped one (`reloc_heading_sectors = "
      << shipped.reloc_heading_sectors << "`, `reloc_per_tile = " << shipped.reloc_per_tile
      << "`: each tile searched per heading sector, its best distinct poses kept), then both verify the best "
      << shipped.reloc_hypotheses
      << " by ICP. Right: accepted within 0.3 m and 5 deg of the truth; wrong: accepted elsewhere; failed: "
         "no candidate, none verified, or ambiguous (the localizer retries on the next period, the navigator spins "
         "meanwhile). Thread CPU time per relocalization.\n\n"
      << "| scans | search | right | wrong | failed | CPU ms mean | CPU ms max | right / 1-per-tile's |\n"
         "|---|---|---|---|---|---|---|---|\n";
    for (size_t v = 0; v < variants.size(); ++v) {
      const auto& [a, b] = tallies[v];
      for (int which = 0; which < 2; ++which) {
        const Tally& t = which == 0 ? a : b;
        o << "| " << variants[v].name << " | " << (which == 0 ? "1 per tile" : "multi") << " | " << t.ok << " / "
          << t.n << " | " << t.wrong << " | " << t.failed << " | " << fmt("%.0f", t.ms_sum / t.n) << " | "
          << fmt("%.0f", t.ms_max) << " | "
          << (which == 0 ? "1.00" : (a.ok ? fmt("%.2f", double(b.ok) / a.ok) : "–")) << " |\n";
      }
    }
    std::printf("\n%s", o.str().c_str());
    if (docs) common::replaceMarkedSection(src + "/docs/benchmarks.md", "relocalization", o.str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_relocalization: %s\n", e.what());
    return 1;
  }
}
