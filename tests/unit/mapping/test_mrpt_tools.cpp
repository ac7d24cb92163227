// Our map files opened by MRPT's own command-line tools: observations2map
// rebuilds a grid from our .simplemap, ros-map-yaml2mrpt converts our ROS map.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <mrpt/maps/COccupancyGridMap2D.h>

#include "CarmenScans.h"
#include "slamnav/mapping/GridMapStats.h"
#include "slamnav/mapping/MapOutputs.h"
#include "slamnav/mapping/PriorMap.h"

using namespace slamnav;

namespace {
const std::string kData = SLAMNAV_SHARED_DATASETS;

bool haveTool(const std::string& name) { return std::system(("command -v " + name + " >/dev/null").c_str()) == 0; }

int runTool(const std::string& cmd) { return std::system(("timeout 120 " + cmd + " </dev/null >/dev/null 2>&1").c_str()); }

struct Written {
  std::string dir;
  std::vector<mapping::PosedScan> scans;
  mapping::MapProducts maps;
};

const Written& acesMaps() {
  static const Written w = [] {
    Written x;
    x.dir = (std::filesystem::temp_directory_path() / "slamnav_mapping_tools").string();
    std::filesystem::remove_all(x.dir);
    x.scans = testdata::carmenScansAtGroundTruth(kData + "/carmen/aces.log.gz", kData + "/carmen/aces.gt.tum", 200);
    x.maps = mapping::buildMaps(x.scans, {}, {});
    mapping::writeMapOutputs(x.dir, x.scans, x.maps, {});
    return x;
  }();
  return w;
}

// Of the cells that are occupied in `a`, the fraction that are occupied-ish
// (p(free) < 0.5) within one cell in `b` (both grids in the same frame).
double occupiedAgreement(const mrpt::maps::COccupancyGridMap2D& a, const mrpt::maps::COccupancyGridMap2D& b) {
  std::size_t n = 0, hit = 0;
  for (unsigned cy = 0; cy < a.getSizeY(); ++cy)
    for (unsigned cx = 0; cx < a.getSizeX(); ++cx) {
      if (mapping::classifyCell(a.getCell(int(cx), int(cy))) != mapping::CellClass::Occupied) continue;
      ++n;
      const float x = a.idx2x(cx), y = a.idx2y(cy);
      bool near = false;
      for (int dx = -1; dx <= 1; ++dx)
        for (int dy = -1; dy <= 1; ++dy) near |= b.getPos(x + dx * a.getResolution(), y + dy * a.getResolution()) < 0.5;
      hit += near;
    }
  return n ? double(hit) / double(n) : 0.0;
}
}  // namespace

TEST(MrptTools, Observations2mapRebuildsOurSimplemap) {
  if (!haveTool("observations2map")) GTEST_SKIP() << "observations2map (mrpt-apps) not installed";
  const auto& w = acesMaps();
  const std::string ini = w.dir + "/o2m.ini";
  std::ofstream(ini) << "[MappingApplication]\noccupancyGrid_count=1\npointsMap_count=0\n"
                        "[MappingApplication_occupancyGrid_00_creationOpts]\nresolution=0.05\n"
                        "[MappingApplication_occupancyGrid_00_insertOpts]\nmaxDistanceInsertion=30\n";
  ASSERT_EQ(runTool("observations2map " + ini + " " + w.dir + "/map.simplemap " + w.dir + "/o2m"), 0);
  const auto theirs = mapping::loadPriorMap(w.dir + "/o2m_gridmap_no00.gridmap");
  const double agree = occupiedAgreement(*w.maps.grid, *theirs);
  std::printf("observations2map on our simplemap: %.1f %% of our occupied cells occupied in MRPT's grid\n", 100 * agree);
  EXPECT_GT(agree, 0.95);
}

TEST(MrptTools, RosMapYaml2mrptConvertsOurRosMap) {
  if (!haveTool("ros-map-yaml2mrpt")) GTEST_SKIP() << "ros-map-yaml2mrpt (mrpt-apps) not installed";
  const auto& w = acesMaps();
  const std::string out = w.dir + "/converted";
  std::filesystem::create_directories(out);
  ASSERT_EQ(runTool("ros-map-yaml2mrpt -q -w -i " + w.dir + "/map.yaml -d " + out), 0);
  const auto theirs = mapping::loadPriorMap(out + "/map.gridmap.gz");
  const auto& ours = *w.maps.grid;
  EXPECT_EQ(theirs->getSizeX(), ours.getSizeX());
  EXPECT_EQ(theirs->getSizeY(), ours.getSizeY());
  EXPECT_NEAR(theirs->getXMin(), ours.getXMin(), 1e-3);
  EXPECT_NEAR(theirs->getYMin(), ours.getYMin(), 1e-3);
  EXPECT_GT(occupiedAgreement(ours, *theirs), 0.99);
}
