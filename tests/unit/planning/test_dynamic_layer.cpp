#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "GridFixtures.h"
#include "slamnav/planning/DynamicLayer.h"
#include "slamnav/planning/InflationLayer.h"

using namespace slamnav::planning;
using slamnav::common::Pose2;
using fixtures::geometry;

namespace {
// 10 m x 10 m at 0.05 m, a static wall along x = 9 m.
Costmap staticMap() {
  OccupancyGrid grid(geometry(200, 200), 0);
  for (int y = 0; y < 200; ++y) grid.at(180, y) = OccupancyGrid::kOccupied;
  return buildStaticCostmap(grid, Footprint::circle(0.2), InflationParams{});
}

// A single-ray scan from (1, 5) along +x.
LaserScan2 ray(double range_m, double stamp_s) {
  LaserScan2 s;
  s.T_map_laser = Pose2(1.0, 5.0, 0.0);
  s.stamp_s = stamp_s;
  s.range_max_m = 12.0;
  s.ranges_m = {static_cast<float>(range_m)};
  return s;
}

Eigen::Vector2i cellOf(const Costmap& cm, double x, double y) { return cm.geometry.worldToCell({x, y}); }
}  // namespace

TEST(DynamicLayer, MarksEchoAndAddsSeedCost) {
  const Costmap base = staticMap();
  DynamicLayerParams p;
  DynamicLayer layer(base, p);
  layer.addScan(ray(3.0, 0.0));  // echo at (4, 5)
  const Eigen::Vector2i hit = cellOf(base, 4.0, 5.0);
  EXPECT_TRUE(layer.isMarked(hit.x(), hit.y()));
  const Costmap cm = layer.apply(base, 0.1);
  EXPECT_EQ(cm.at(hit.x(), hit.y()), cost::kLethal);
  EXPECT_EQ(cm.at(hit.x(), hit.y() + 3), cost::kInscribed);  // 0.15 m < 0.2 m inscribed
  // 1 m away, free base: min(0 + 100 exp(-1/2), cap).
  EXPECT_NEAR(cm.at(hit.x(), hit.y() + 20), 100 * std::exp(-0.5), 1.0);
  EXPECT_NEAR(cm.at(hit.x(), hit.y() - 40), 100 * std::exp(-1.0), 1.0);
  const double far_m = (cm.geometry.cellCenter({10, 10}) - Eigen::Vector2d(4.025, 5.025)).norm();
  EXPECT_NEAR(cm.at(10, 10), 100 * std::exp(-far_m / 2), 1.0);
}

TEST(DynamicLayer, CostIsCappedAndLethalCellsKept) {
  const Costmap base = staticMap();
  DynamicLayerParams p;
  p.cost_gain = 200;
  p.cost_cap = 230;
  DynamicLayer layer(base, p);
  layer.addScan(ray(7.5, 0.0));  // echo at (8.5, 5), 0.5 m from the wall
  const Costmap cm = layer.apply(base, 0.0);
  const Eigen::Vector2i c = cellOf(base, 8.5, 5.3);
  EXPECT_EQ(cm.at(c.x(), c.y()), 230);
  EXPECT_EQ(cm.at(180, 100), cost::kLethal);
}

TEST(DynamicLayer, LaterRayThroughTheCellClearsIt) {
  const Costmap base = staticMap();
  DynamicLayer layer(base, DynamicLayerParams{});
  layer.addScan(ray(3.0, 0.0));
  ASSERT_EQ(layer.markCount(), 1u);
  layer.addScan(ray(6.0, 0.2));  // the obstacle walked away: the ray passes through
  const Eigen::Vector2i old_hit = cellOf(base, 4.0, 5.0);
  EXPECT_FALSE(layer.isMarked(old_hit.x(), old_hit.y()));
  // Only the new echo at (7, 5) remains, 3 m away.
  EXPECT_NEAR(layer.apply(base, 0.2).at(old_hit.x(), old_hit.y()), 100 * std::exp(-1.5), 1.0);
}

TEST(DynamicLayer, MaxRangeRayClears) {
  const Costmap base = staticMap();
  DynamicLayer layer(base, DynamicLayerParams{});
  layer.addScan(ray(3.0, 0.0));
  layer.addScan(ray(std::numeric_limits<double>::infinity(), 0.1));  // no echo
  EXPECT_EQ(layer.apply(base, 0.1).cells, base.cells);
  layer.addScan(ray(3.0, 0.2));
  layer.addScan(ray(12.0, 0.3));  // == range_max: no echo either
  EXPECT_EQ(layer.apply(base, 0.3).cells, base.cells);
}

TEST(DynamicLayer, UnseenMarksDecay) {
  const Costmap base = staticMap();
  DynamicLayerParams p;
  p.decay_time_s = 1.0;
  DynamicLayer layer(base, p);
  layer.addScan(ray(3.0, 10.0));
  EXPECT_NE(layer.apply(base, 10.9).cells, base.cells);
  EXPECT_EQ(layer.apply(base, 11.1).cells, base.cells);
  EXPECT_EQ(layer.markCount(), 0u);
}

TEST(DynamicLayer, EchoesOnStaticObstaclesAreNotMarked) {
  const Costmap base = staticMap();
  DynamicLayer layer(base, DynamicLayerParams{});
  layer.addScan(ray(8.02, 0.0));  // hits the wall at x = 9.0..9.05
  EXPECT_EQ(layer.markCount(), 0u);
  EXPECT_EQ(layer.apply(base, 0.0).cells, base.cells);
}

TEST(DynamicLayer, FarEchoesOnlyClear) {
  const Costmap base = staticMap();
  DynamicLayerParams p;
  p.mark_max_range_m = 2.0;
  DynamicLayer layer(base, p);
  layer.addScan(ray(3.0, 0.0));
  EXPECT_EQ(layer.markCount(), 0u);
}

#include "slamnav/planning/CostmapWindow.h"

TEST(DynamicLayer, WindowMatchesTheFullMapAndSeesMarksOutsideIt) {
  const Costmap base = staticMap();
  DynamicLayer layer(base, DynamicLayerParams{});
  layer.addScan(ray(3.0, 0.0));  // mark at (4, 5)
  const Costmap full = layer.apply(base, 0.0);
  // A 2 m window centred 1.5 m beside the mark: the mark itself is outside it.
  const Costmap win = layer.apply(extractWindow(base, {5.5, 5.0}, 2.0), 0.0);
  const Eigen::Vector2i off = windowOffset(base.geometry, win.geometry);
  int differing = 0, raised = 0;
  for (int y = 0; y < win.geometry.height; ++y)
    for (int x = 0; x < win.geometry.width; ++x) {
      differing += win.at(x, y) != full.at(x + off.x(), y + off.y());
      raised += win.at(x, y) > base.at(x + off.x(), y + off.y());
    }
  EXPECT_EQ(differing, 0);
  EXPECT_GT(raised, 1000);
}

TEST(CostmapWindow, CropsAlignedAndPadsWithLethal) {
  const Costmap base = staticMap();
  const Costmap w = extractWindow(base, {0.325, 0.325}, 1.0);  // centre of cell (6, 6); hangs over the corner
  EXPECT_EQ(w.geometry.width, 20);
  const Eigen::Vector2i off = windowOffset(base.geometry, w.geometry);
  EXPECT_EQ(off, Eigen::Vector2i(-4, -4));
  EXPECT_EQ(w.at(0, 0), cost::kLethal);
  EXPECT_EQ(w.at(10, 10), base.at(6, 6));
  Costmap shifted = w;
  shifted.geometry.origin_x_m += 0.01;
  EXPECT_THROW(windowOffset(base.geometry, shifted.geometry), std::invalid_argument);
}

TEST(DynamicLayer, MovingObstacleLeavesNoTrail) {
  const Costmap base = staticMap();
  DynamicLayerParams p;
  p.decay_time_s = 100.0;  // only clearing may remove the trail
  DynamicLayer layer(base, p);
  // A 0.3 m disc crossing a 61-ray fan (+-30 deg) from y = 3.5 to y = 6.5 at x = 4.
  const auto scanWithDisc = [](double disc_y, double stamp) {
    LaserScan2 s = ray(0, stamp);
    s.angle_min_rad = -M_PI / 6, s.angle_increment_rad = M_PI / 180, s.ranges_m.clear();
    for (int k = 0; k <= 60; ++k) {
      const double a = s.angle_min_rad + k * s.angle_increment_rad;
      const Eigen::Vector2d d(std::cos(a), std::sin(a)), c(4.0 - 1.0, disc_y - 5.0);  // disc centre, laser frame
      const double b = d.dot(c), disc = b * b - c.squaredNorm() + 0.3 * 0.3;
      s.ranges_m.push_back(disc >= 0 ? static_cast<float>(b - std::sqrt(disc)) : std::numeric_limits<float>::infinity());
    }
    return s;
  };
  std::size_t peak = 0;
  for (int k = 0; k <= 30; ++k) {
    layer.addScan(scanWithDisc(3.5 + 0.1 * k, 0.1 * k));
    peak = std::max(peak, layer.markCount());
  }
  EXPECT_GT(peak, 5u);
  layer.addScan(scanWithDisc(20.0, 3.2));  // gone: every ray is a no-echo ray through the old positions
  EXPECT_EQ(layer.markCount(), 0u);
  EXPECT_EQ(layer.apply(base, 3.2).cells, base.cells);
}

TEST(LaserScan2, EchoPointsSkipInvalidAndNoEcho) {
  LaserScan2 s;
  s.angle_min_rad = -M_PI / 2, s.angle_increment_rad = M_PI / 2, s.range_max_m = 5.0, s.range_min_m = 0.1;
  s.ranges_m = {1.0f, std::numeric_limits<float>::quiet_NaN(), 5.0f, 0.05f};
  s.ranges_m[2] = 2.0f;  // -90, 0 (NaN), +90 deg, then 180 deg (too short)
  const auto pts = echoPoints(s, Pose2(0.2, 0.0, 0.0));  // laser 0.2 m ahead of the base
  ASSERT_EQ(pts.size(), 2u);
  EXPECT_NEAR(pts[0].x(), 0.2, 1e-12);
  EXPECT_NEAR(pts[0].y(), -1.0, 1e-12);
  EXPECT_NEAR(pts[1].y(), 2.0, 1e-12);
}
