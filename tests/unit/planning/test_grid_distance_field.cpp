// Travel distance to a goal over the costmap: exact on open ground (8-connected
// metric), around a wall rather than through it, unreachable cells +inf, the
// search box respected.
#include <gtest/gtest.h>

#include <cmath>

#include "GridFixtures.h"
#include "slamnav/planning/GridDistanceField.h"
#include "slamnav/planning/InflationLayer.h"

using namespace slamnav::planning;

namespace {
Costmap costmapOf(const OccupancyGrid& g) {
  InflationParams p;
  p.inflation_radius_m = 0.3;
  return buildStaticCostmap(g, Footprint::circle(0.1), p);
}
const Eigen::Vector2d kBig(1e3, 1e3);
}  // namespace

TEST(GridDistanceField, OpenGroundIsTheOctileDistance) {
  const Costmap c = costmapOf(OccupancyGrid(fixtures::geometry(100, 100), 0));
  const Eigen::Vector2d goal(2.525, 2.525);
  const auto f = distanceFromGoal(c, goal, false, -kBig, kBig);
  EXPECT_NEAR(f.at(goal), 0.0, 1e-9);
  EXPECT_NEAR(f.at({2.525 + 1.0, 2.525}), 1.0, 1e-4);                     // 20 straight cells
  EXPECT_NEAR(f.at({2.525 + 1.0, 2.525 + 1.0}), 20 * 0.05 * std::sqrt(2.0), 1e-4);  // 20 diagonal cells
}

TEST(GridDistanceField, GoesAroundAWallNotThroughIt) {
  // A wall at x = 2.5 m from y = 0 to 4 m; the way round is above it.
  OccupancyGrid g(fixtures::geometry(100, 100), 0);
  for (int y = 0; y < 80; ++y) g.at(50, y) = OccupancyGrid::kOccupied;
  const Costmap c = costmapOf(g);
  const Eigen::Vector2d goal(3.5, 1.0), other_side(1.5, 1.0);
  const auto f = distanceFromGoal(c, goal, false, -kBig, kBig);
  const double straight = (goal - other_side).norm();
  EXPECT_GT(f.at(other_side), straight + 5.0);  // up ~3 m past the wall end and back down
  EXPECT_TRUE(std::isinf(f.at({2.525, 1.0})));    // the wall itself
}

TEST(GridDistanceField, EnclosedCellsAndCellsOutsideTheBoxAreUnreachable) {
  OccupancyGrid g(fixtures::geometry(100, 100), 0);
  for (int i = 60; i <= 80; ++i) g.at(i, 60) = g.at(i, 80) = g.at(60, i) = g.at(80, i) = OccupancyGrid::kOccupied;
  const Costmap c = costmapOf(g);
  const auto f = distanceFromGoal(c, {1.0, 1.0}, false, -kBig, kBig);
  EXPECT_TRUE(std::isinf(f.at({3.5, 3.5})));  // inside the closed box
  EXPECT_TRUE(std::isfinite(f.at({4.5, 1.0})));
  const auto boxed = distanceFromGoal(c, {1.0, 1.0}, false, {0, 0}, {2, 2});
  EXPECT_TRUE(std::isfinite(boxed.at({1.9, 1.9})));
  EXPECT_TRUE(std::isinf(boxed.at({4.5, 1.0})));
}
