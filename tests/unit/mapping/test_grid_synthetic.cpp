// Known geometry: a 10 m x 10 m square room seen by a laser mounted off-centre
// and rotated on the robot; the walls must appear where
// T_map_base * T_base_sensor * ray puts them.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/maps/CSimplePointsMap.h>
#include <mrpt/obs/CObservation2DRangeScan.h>

#include "slamnav/mapping/GridMapBuilder.h"
#include "slamnav/mapping/GridMapStats.h"
#include "slamnav/mapping/MappingConfig.h"
#include "slamnav/mapping/PointMapBuilder.h"
#include "slamnav/common/Error.h"

using namespace slamnav;
using common::Pose2;

namespace {
const Pose2 kT_base_sensor(0.3, 0.1, M_PI / 2);

// Walls inside cells, not on a cell border where float rounding picks either side.
constexpr double kHalf = 4.97;

// Distance from o along unit direction d to the wall of the square |x|,|y| <= kHalf.
double rayToWall(const Eigen::Vector2d& o, const Eigen::Vector2d& d) {
  double t = 1e9;
  for (int k = 0; k < 2; ++k)
    if (std::abs(d[k]) > 1e-12) t = std::min(t, ((d[k] > 0 ? kHalf : -kHalf) - o[k]) / d[k]);
  return t;
}

mapping::PosedScan simulate(const Pose2& T_map_base) {
  auto scan = mrpt::obs::CObservation2DRangeScan::Create();
  scan->aperture = float(M_PI);
  scan->rightToLeft = true;
  scan->maxRange = 30.0f;
  scan->sensorPose = mrpt::poses::CPose3D(kT_base_sensor.x, kT_base_sensor.y, 0, kT_base_sensor.yaw, 0, 0);
  scan->resizeScan(181);
  const Pose2 T_map_sensor = T_map_base * kT_base_sensor;
  for (std::size_t i = 0; i < 181; ++i) {
    const double a = T_map_sensor.yaw + scan->getScanAngle(i);
    scan->setScanRange(i, float(rayToWall(T_map_sensor.translation(), {std::cos(a), std::sin(a)})));
    scan->setScanRangeValidity(i, true);
  }
  return {T_map_base, scan};
}

std::vector<Eigen::Vector2d> endpoints(const mapping::PosedScan& s, const Pose2& T_base_sensor) {
  std::vector<Eigen::Vector2d> out;
  const Pose2 T_map_sensor = s.T_map_base * T_base_sensor;
  for (std::size_t i = 0; i < s.scan->getScanSize(); ++i) {
    const double r = s.scan->getScanRange(i), a = s.scan->getScanAngle(i);
    out.push_back(T_map_sensor * Eigen::Vector2d(r * std::cos(a), r * std::sin(a)));
  }
  return out;
}

// MRPT traces beams in fixed point: an endpoint lands in its cell or a neighbour.
bool occupiedNear(const mrpt::maps::COccupancyGridMap2D& g, const Eigen::Vector2d& p) {
  bool any = false;
  for (int dx = -1; dx <= 1; ++dx)
    for (int dy = -1; dy <= 1; ++dy) any |= g.getCell(g.x2idx(p.x()) + dx, g.y2idx(p.y()) + dy) < 0.5;
  return any;
}

double occupiedFraction(const mrpt::maps::COccupancyGridMap2D& g, const std::vector<Eigen::Vector2d>& pts) {
  std::size_t n = 0;
  for (const auto& p : pts) n += occupiedNear(g, p);
  return double(n) / double(pts.size());
}
}  // namespace

TEST(GridSynthetic, WallsAppearAtTheComposedSensorPose) {
  const std::vector<mapping::PosedScan> scans = {simulate(Pose2(1.0, -0.5, 0.5)), simulate(Pose2(-1.0, 1.0, 2.0)),
                                                 simulate(Pose2(0.0, 0.0, -1.5)), simulate(Pose2(2.0, 2.0, 3.0))};
  mapping::GridMapParams p;
  p.resolution_m = 0.05;
  const auto grid = mapping::buildGridMap(scans, p);
  ASSERT_TRUE(grid);
  // Bounds fitted to the walls plus the margin.
  EXPECT_NEAR(grid->getXMin(), -kHalf - p.bounds_margin_m, 0.1);
  EXPECT_NEAR(grid->getYMax(), kHalf + p.bounds_margin_m, 0.1);
  for (const auto& s : scans) {
    EXPECT_GT(occupiedFraction(*grid, endpoints(s, kT_base_sensor)), 0.97);
    // Ignoring T_base_sensor would put the endpoints elsewhere.
    EXPECT_LT(occupiedFraction(*grid, endpoints(s, Pose2())), 0.3);
    const Pose2 T_map_sensor = s.T_map_base * kT_base_sensor;
    EXPECT_GT(grid->getPos(float(T_map_sensor.x), float(T_map_sensor.y)), 0.8);  // the sensor sees free space
  }
  EXPECT_NEAR(grid->getPos(6.0f, 6.0f), 0.5, 1e-3);  // outside the room: never observed
  // Four scans update each cell a few times at most: count by p(free) vs 0.5.
  std::size_t freeish = 0, occupiedish = 0;
  for (unsigned cy = 0; cy < grid->getSizeY(); ++cy)
    for (unsigned cx = 0; cx < grid->getSizeX(); ++cx) {
      const float v = grid->getCell(int(cx), int(cy));
      freeish += v > 0.5f;
      occupiedish += v < 0.5f;
    }
  EXPECT_GT(freeish, 5000u);  // of 40000 cells in the room; 1 deg beams leave gaps
  EXPECT_GT(occupiedish, 400u);  // the 40 m of walls are 800 cells, partly seen
  EXPECT_LT(occupiedish, 2000u);
  const auto stats = mapping::gridMapStats(*grid);
  EXPECT_EQ(stats.size_x * stats.size_y, stats.free + stats.occupied + stats.unknown);
}

TEST(GridSynthetic, IncrementalBuilderGrowsAndPointMapHoldsEndpoints) {
  mapping::GridMapParams p;
  mapping::GridMapBuilder builder(p, -1, 1, -1, 1);  // far too small: MRPT grows it
  const auto s = simulate(Pose2(0.5, 0.5, 0.2));
  EXPECT_TRUE(builder.insert(s));
  EXPECT_EQ(builder.inserted(), 1u);
  EXPECT_LT(builder.grid()->getXMin(), -4.9);
  EXPECT_GT(builder.grid()->getYMax(), 4.9);

  mapping::PointMapParams pp;
  pp.min_point_spacing_m = 0.0;
  const auto points = mapping::buildPointMap({s}, pp);
  ASSERT_EQ(points->size(), 181u);
  const auto expected = endpoints(s, kT_base_sensor);
  for (std::size_t i = 0; i < expected.size(); i += 30) {
    float x, y, z;
    points->getPoint(i, x, y, z);
    EXPECT_NEAR(x, expected[i].x(), 1e-3);
    EXPECT_NEAR(y, expected[i].y(), 1e-3);
  }
}

TEST(GridSynthetic, DivergedPosesAreRefusedNotAllocated) {
  mapping::GridMapParams p;
  const std::vector<mapping::PosedScan> scans = {simulate(Pose2(0, 0, 0)), simulate(Pose2(0, 0, 0))};
  auto far = scans;
  far[1].T_map_base = Pose2(1e6, 1e6, 0);
  try {
    mapping::buildGridMap(far, p);
    FAIL();
  } catch (const common::Error& e) {
    EXPECT_NE(std::string(e.what()).find("max_grid_cells"), std::string::npos) << e.what();
  }
}

TEST(GridSynthetic, ConfigSectionsAreStrict) {
  config::Loader ok(config::IniFile::fromString(
      "[grid_map]\nresolution_m = 0.1\nlikelihood_method = ray_tracing\n[map_output]\nwrite_scene = false\n", "m.ini"));
  const auto cfg = mapping::loadMappingConfig(ok);
  ok.finish();
  EXPECT_DOUBLE_EQ(cfg.grid.resolution_m, 0.1);
  EXPECT_FALSE(cfg.output.write_scene);
  auto errorOf = [](const std::string& text) {
    try {
      config::Loader l(config::IniFile::fromString(text, "m.ini"));
      mapping::loadMappingConfig(l);
      l.finish();
    } catch (const common::ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(errorOf("[grid_map]\nresolution = 0.1\n").find("did you mean 'resolution_m'"), std::string::npos);
  EXPECT_NE(errorOf("[grid_map]\nlikelihood_method = thrun\n").find("likelihood_method"), std::string::npos);
  EXPECT_NE(errorOf("[grid_map]\nfit_bounds_to_scans = false\nx_min_m = 5\nx_max_m = 1\n").find("bounds are empty"),
            std::string::npos);
  EXPECT_NE(errorOf("[map_output]\nfree_thresh = 0.7\n").find("free_thresh"), std::string::npos);
}

TEST(GridSynthetic, OutputSwitchesChooseTheFiles) {
  const std::vector<mapping::PosedScan> scans = {simulate(Pose2(0, 0, 0)), simulate(Pose2(1, 0, 0.5))};
  const auto maps = mapping::buildMaps(scans, {}, {});
  const std::string dir = (std::filesystem::temp_directory_path() / "slamnav_map_outputs").string();
  std::filesystem::remove_all(dir);
  mapping::MapOutputParams o;
  o.write_scene = o.write_simplemap = o.write_points_ply = false;
  const auto files = mapping::writeMapOutputs(dir, scans, maps, o);
  std::vector<std::string> names;
  for (const auto& f : std::filesystem::directory_iterator(dir)) names.push_back(f.path().filename().string());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"map.gridmap.gz", "map.png", "map.yaml"}));
  EXPECT_EQ(files.size(), 3u);
}

TEST(GridSynthetic, NoScansStillWriteValidEmptyMaps) {
  const auto maps = mapping::buildMaps({}, {}, {});
  ASSERT_TRUE(maps.grid && maps.points);
  EXPECT_EQ(maps.points->size(), 0u);
  EXPECT_EQ(mapping::gridMapStats(*maps.grid).occupied, 0u);
  const std::string dir = (std::filesystem::temp_directory_path() / "slamnav_map_empty").string();
  std::filesystem::remove_all(dir);
  EXPECT_EQ(mapping::writeMapOutputs(dir, {}, maps, {}).size(), 6u);
}
