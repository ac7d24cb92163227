#include <gtest/gtest.h>

#include "GridFixtures.h"
#include "slamnav/planning/AStarPlanner.h"
#include "slamnav/planning/InflationLayer.h"
#include "slamnav/planning/PathBlocked.h"
#include "slamnav/planning/PathSmoother.h"

using namespace slamnav::planning;

namespace {
// Every point on every segment, sampled finely, lies below the inscribed cost.
bool staysInFreeSpace(const std::vector<Eigen::Vector2d>& pts, const Costmap& cm) {
  for (std::size_t i = 1; i < pts.size(); ++i)
    for (int k = 0; k <= 100; ++k)
      if (cm.costAt(pts[i - 1] + (pts[i] - pts[i - 1]) * (k / 100.0)) >= cost::kInscribed) return false;
  return true;
}

Eigen::Vector2d freeCellNear(const Costmap& cm, Eigen::Vector2i c, int step) {
  while (cm.at(c.x(), c.y()) >= cost::kInscribed) c.x() += step;
  return cm.geometry.cellCenter(c);
}
}  // namespace

TEST(PathSmoother, StaysCollisionFreeShorterAndKeepsEndpoints) {
  int smoothed = 0;
  for (unsigned seed = 1; seed <= 30; ++seed) {
    InflationParams ip;
    ip.inflation_radius_m = 0.5;
    const Costmap cm = buildStaticCostmap(fixtures::randomGrid(100, 80, 0.015, seed), Footprint::circle(0.1), ip);
    const Eigen::Vector2d s = freeCellNear(cm, {3, 3}, +1), t = freeCellNear(cm, {95, 75}, -1);
    const PlanResult r = AStarPlanner().plan(cm, s, t);
    if (!r.ok()) continue;
    PathSmootherParams sp;
    const SmoothedPath out = smoothPath(r.points, cm, sp);
    ASSERT_GE(out.points.size(), 2u);
    EXPECT_EQ(out.points.front(), r.points.front());
    EXPECT_EQ(out.points.back(), r.points.back());
    EXPECT_TRUE(staysInFreeSpace(out.points, cm)) << "seed " << seed;
    EXPECT_FALSE(isPathBlocked(out.points, cm));
    EXPECT_LE(out.length_m, r.length_m + 1e-9);
    EXPECT_LT(out.vertices, r.points.size());
    for (std::size_t i = 1; i < out.points.size(); ++i)
      EXPECT_LE((out.points[i] - out.points[i - 1]).norm(), sp.output_spacing_m + 1e-9);
    ++smoothed;
  }
  EXPECT_GT(smoothed, 20);
}

TEST(PathSmoother, StraightensAnOpenFieldStaircase) {
  const Costmap cm = buildStaticCostmap(OccupancyGrid(fixtures::geometry(100, 100), 0), Footprint::circle(0.1), {});
  AStarParams p;
  p.cost_weight = 0;
  const PlanResult r = AStarPlanner(p).plan(cm, cm.geometry.cellCenter({0, 0}), cm.geometry.cellCenter({99, 40}));
  ASSERT_TRUE(r.ok());
  PathSmootherParams sp;
  sp.cost_weight = 0;
  const SmoothedPath out = smoothPath(r.points, cm, sp);
  const double straight = (r.points.back() - r.points.front()).norm();
  EXPECT_GT(r.length_m, 1.03 * straight);  // the grid path is an octile staircase
  EXPECT_NEAR(out.length_m, straight, 1e-6);
  EXPECT_EQ(out.vertices, 2u);
}

TEST(PathSmoother, DoesNotPullThePathOntoTheWalls) {
  // An L-shaped 2 m wide corridor: shortcutting the corner must not hug it.
  OccupancyGrid g(fixtures::geometry(100, 100), OccupancyGrid::kOccupied);
  for (int x = 5; x < 95; ++x)
    for (int y = 5; y < 45; ++y) g.at(x, y) = 0;
  for (int x = 55; x < 95; ++x)
    for (int y = 5; y < 95; ++y) g.at(x, y) = 0;
  InflationParams ip;
  ip.inflation_radius_m = 1.0;
  const Costmap cm = buildStaticCostmap(g, Footprint::circle(0.2), ip);
  const PlanResult r = AStarPlanner().plan(cm, cm.geometry.cellCenter({10, 25}), cm.geometry.cellCenter({75, 90}));
  ASSERT_TRUE(r.ok());
  const SmoothedPath out = smoothPath(r.points, cm, PathSmootherParams{});
  // Away from the endpoints (which sit 0.25 m from an end wall).
  const auto worstCost = [&](const std::vector<Eigen::Vector2d>& pts) {
    int worst = 0;
    for (const auto& pt : pts)
      if ((pt - pts.front()).norm() > 0.5 && (pt - pts.back()).norm() > 0.5)
        worst = std::max<int>(worst, cm.costAt(pt));
    return worst;
  };
  const int worst = worstCost(out.points), worst_in = worstCost(r.points);
  EXPECT_LE(worst, worst_in + 40);  // never the near-wall costs (> 200) the shortest path takes
  EXPECT_LT(worst, 200);
}
