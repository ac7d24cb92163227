#include <gtest/gtest.h>

#include <mrpt/maps/COccupancyGridMap2D.h>

#include "GridFixtures.h"
#include "slamnav/planning/Footprint.h"
#include "slamnav/planning/InflationLayer.h"
#include "slamnav/planning/MrptGridAdapter.h"

using namespace slamnav::planning;
using fixtures::geometry;

TEST(Footprint, PolygonRadii) {
  const Footprint f = Footprint::polygon({{0.4, 0.3}, {-0.2, 0.3}, {-0.2, -0.3}, {0.4, -0.3}});
  EXPECT_NEAR(f.inscribedRadius(), 0.2, 1e-12);
  EXPECT_NEAR(f.circumscribedRadius(), 0.5, 1e-12);
  EXPECT_TRUE(f.contains({0.35, 0.25}));
  EXPECT_FALSE(f.contains({0.45, 0.0}));
  EXPECT_TRUE(f.contains({0.45, 0.0}, 0.06));
  EXPECT_THROW(Footprint::polygon({{1, 1}, {2, 1}, {2, 2}}), std::invalid_argument);  // origin outside
}

TEST(Inflation, LethalInscribedAndDecreasingCost) {
  OccupancyGrid grid(geometry(81, 81), 0);
  grid.at(40, 40) = OccupancyGrid::kOccupied;
  InflationParams p;
  p.inflation_radius_m = 1.0;
  const Costmap cm = buildStaticCostmap(grid, Footprint::circle(0.3), p);
  EXPECT_EQ(cm.at(40, 40), cost::kLethal);
  EXPECT_EQ(cm.at(46, 40), cost::kInscribed);  // 0.30 m
  EXPECT_EQ(cm.at(44, 44), cost::kInscribed);  // 0.28 m
  EXPECT_LT(cm.at(47, 40), cost::kInscribed);  // 0.35 m
  int previous = cost::kInscribed;
  for (int x = 47; x <= 60; ++x) {
    EXPECT_LE(cm.at(x, 40), previous) << x;
    previous = cm.at(x, 40);
  }
  EXPECT_GT(cm.at(55, 40), 0);
  EXPECT_EQ(cm.at(61, 40), 0);  // 1.05 m, beyond the inflation radius
  EXPECT_EQ(cm.at(0, 0), 0);
  // Graded like Nav2: 252 * exp(-3 * (0.5 - 0.3)).
  EXPECT_EQ(cm.at(50, 40), inflationCost(0.5, 0.3, p));
  EXPECT_NEAR(inflationCost(0.5, 0.3, p), 252 * std::exp(-0.6), 0.5);
}

TEST(Inflation, UnknownCellsStayUnknownOrBecomeLethal) {
  OccupancyGrid grid(geometry(20, 20), 0);
  grid.at(5, 5) = OccupancyGrid::kUnknown;
  InflationParams p;
  EXPECT_EQ(buildStaticCostmap(grid, Footprint::circle(0.1), p).at(5, 5), cost::kUnknown);
  p.unknown_is_lethal = true;
  const Costmap cm = buildStaticCostmap(grid, Footprint::circle(0.1), p);
  EXPECT_EQ(cm.at(5, 5), cost::kLethal);
  EXPECT_EQ(cm.at(6, 5), cost::kInscribed);
}

TEST(Inflation, PolygonCircumscribedCost) {
  OccupancyGrid grid(geometry(10, 10), 0);
  const Footprint f = Footprint::polygon({{0.4, 0.3}, {-0.2, 0.3}, {-0.2, -0.3}, {0.4, -0.3}});
  InflationParams p;
  const Costmap cm = buildStaticCostmap(grid, f, p);
  EXPECT_EQ(cm.inscribed_radius_m, 0.2);
  EXPECT_EQ(cm.circumscribed_cost, inflationCost(0.5 + std::sqrt(2.0) * 0.05, 0.2, p));
}

TEST(MrptGridAdapter, RoundTripKeepsOccupancyAndGeometry) {
  OccupancyGrid grid(geometry(30, 20, 0.1), 0);
  grid.geometry.origin_x_m = -1.0;
  grid.geometry.origin_y_m = 2.0;
  grid.at(3, 4) = OccupancyGrid::kOccupied;
  grid.at(7, 8) = OccupancyGrid::kUnknown;
  mrpt::maps::COccupancyGridMap2D mrpt_map;
  toMrpt(grid, mrpt_map);
  EXPECT_LT(mrpt_map.getCell(3, 4), 0.1f);  // MRPT: low value = occupied
  EXPECT_GT(mrpt_map.getCell(0, 0), 0.9f);
  const OccupancyGrid back = fromMrpt(mrpt_map);
  ASSERT_EQ(back.geometry.width, 30);
  ASSERT_EQ(back.geometry.height, 20);
  EXPECT_NEAR(back.geometry.resolution_m, 0.1, 1e-6);
  EXPECT_NEAR(back.geometry.origin_x_m, -1.0, 1e-6);
  EXPECT_NEAR(back.geometry.origin_y_m, 2.0, 1e-6);
  EXPECT_GE(back.at(3, 4), 95);
  EXPECT_LE(back.at(0, 0), 5);
  EXPECT_EQ(back.at(7, 8), OccupancyGrid::kUnknown);
}
