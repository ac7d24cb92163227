#include <gtest/gtest.h>

#include <random>

#include "TestWorlds.h"
#include "slamnav/sim/OptimalPath.h"

using namespace slamnav::sim;

TEST(OptimalPath, DistanceTransformMatchesBruteForce) {
  auto g = std::make_shared<mrpt::maps::COccupancyGridMap2D>(0.0f, 3.0f, 0.0f, 2.0f, 0.1f);
  g->fill(1.0f);
  std::mt19937 rng(5);
  for (int i = 0; i < 25; ++i) g->setCell(rng() % g->getSizeX(), rng() % g->getSizeY(), 0.0f);
  const WorldMap world(g);
  const auto d = obstacleDistance(world);
  for (int y = 0; y < world.sizeY(); ++y)
    for (int x = 0; x < world.sizeX(); ++x) {
      double best = 1e9;
      for (int v = 0; v < world.sizeY(); ++v)
        for (int u = 0; u < world.sizeX(); ++u)
          if (!world.isFree(u, v)) best = std::min(best, 0.1 * std::hypot(u - x, v - y));
      ASSERT_NEAR(d[y * world.sizeX() + x], best, 1e-4) << x << "," << y;
    }
}

TEST(OptimalPath, OpenSpaceLengthIsTheStraightLine) {
  const WorldMap world = test::boxWorld(10, 0.05);
  const auto path = shortestGridPath(world, obstacleDistance(world), 0.25, {1, 1}, {8, 5});
  ASSERT_TRUE(path);
  EXPECT_NEAR(path->length_m, std::hypot(7.0, 4.0), 0.08);
  EXPECT_GT(path->grid_length_m, path->length_m);  // the 8-connected metric overestimates
}

TEST(OptimalPath, GoesAroundAWallAndFailsWhenTheGapIsTooNarrow) {
  // Wall across x = 5 with a gap y in [4.6, 5.4] (0.8 m wide).
  auto g = std::make_shared<mrpt::maps::COccupancyGridMap2D>(0.0f, 10.0f, 0.0f, 10.0f, 0.05f);
  g->fill(1.0f);
  for (unsigned cy = 0; cy < g->getSizeY(); ++cy) {
    const double y = g->idx2y(cy);
    if (y > 4.6 && y < 5.4) continue;
    for (unsigned cx = g->x2idx(4.9); cx <= unsigned(g->x2idx(5.1)); ++cx) g->setCell(cx, cy, 0.0f);
  }
  const WorldMap world(g);
  const auto d = obstacleDistance(world);
  const auto through = shortestGridPath(world, d, 0.3, {2, 2}, {8, 2});
  ASSERT_TRUE(through);
  EXPECT_NEAR(through->length_m, 2 * std::hypot(3.0, 3.0), 0.3);
  EXPECT_FALSE(shortestGridPath(world, d, 0.45, {2, 2}, {8, 2}));  // a 0.9 m robot does not fit
  EXPECT_FALSE(shortestGridPath(world, d, 0.3, {2, 2}, {5, 2}));   // goal inside the wall
}
