#include <gtest/gtest.h>

#include <limits>
#include <queue>

#include "GridFixtures.h"
#include "slamnav/planning/AStarPlanner.h"
#include "slamnav/planning/InflationLayer.h"
#include "slamnav/planning/PathBlocked.h"
#include "slamnav/planning/TraversalCost.h"

using namespace slamnav::planning;
using fixtures::geometry;

namespace {
// Reference: plain Dijkstra on the same graph (8-connected, no corner cutting).
double dijkstraCost(const Costmap& cm, const Eigen::Vector2i& s, const Eigen::Vector2i& t, double weight) {
  const TraversalCost tc(weight, false);
  const GridGeometry& g = cm.geometry;
  std::vector<double> dist(g.cellCount(), std::numeric_limits<double>::infinity());
  using Item = std::pair<double, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> q;
  dist[g.index(s)] = 0;
  q.push({0, g.index(s)});
  while (!q.empty()) {
    const auto [d, i] = q.top();
    q.pop();
    if (d > dist[i]) continue;
    const int x = int(i % g.width), y = int(i / g.width);
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy) {
        const int nx = x + dx, ny = y + dy;
        if ((!dx && !dy) || !g.inBounds(nx, ny) || !tc.passable(cm.at(nx, ny))) continue;
        if (dx && dy && (!tc.passable(cm.at(nx, y)) || !tc.passable(cm.at(x, ny)))) continue;
        const double nd = d + ((dx && dy) ? std::sqrt(2.0) : 1.0) * tc.factor[cm.at(nx, ny)];
        if (nd < dist[g.index(nx, ny)]) dist[g.index(nx, ny)] = nd, q.push({nd, g.index(nx, ny)});
      }
  }
  return dist[g.index(t)];
}

Costmap inflate(const OccupancyGrid& g, double radius = 0.05) {
  InflationParams p;
  p.inflation_radius_m = 0.4;
  return buildStaticCostmap(g, Footprint::circle(radius), p);
}
}  // namespace

TEST(AStar, CostEqualsDijkstraOnRandomGrids) {
  int compared = 0, unreachable = 0;
  for (unsigned seed = 1; seed <= 80; ++seed) {
    const Costmap cm = inflate(fixtures::randomGrid(60, 45, 0.25 + 0.02 * (seed % 10), seed), 0.01);
    for (double weight : {0.0, 3.0}) {
      AStarParams p;
      p.cost_weight = weight;
      AStarPlanner planner(p);
      const Eigen::Vector2d s = cm.geometry.cellCenter({2 + int(seed % 5), 3}), t = cm.geometry.cellCenter({55, 40});
      const Eigen::Vector2i sc = cm.geometry.worldToCell(s), tc = cm.geometry.worldToCell(t);
      if (cm.at(sc.x(), sc.y()) >= cost::kInscribed || cm.at(tc.x(), tc.y()) >= cost::kInscribed) continue;
      const double ref = dijkstraCost(cm, sc, tc, weight);
      const PlanResult r = planner.plan(cm, s, t);
      if (!std::isfinite(ref)) {
        EXPECT_EQ(r.status, PlanStatus::NoPath);
        ++unreachable;
        continue;
      }
      ASSERT_TRUE(r.ok()) << toString(r.status) << " seed " << seed;
      EXPECT_NEAR(r.cost, ref, 1e-9 * ref) << "seed " << seed << " weight " << weight;
      // The returned cells form a connected, passable path whose cost is r.cost.
      const TraversalCost tcost(weight, false);
      double sum = 0;
      for (std::size_t i = 1; i < r.cells.size(); ++i) {
        const Eigen::Vector2i d = r.cells[i] - r.cells[i - 1];
        ASSERT_LE(d.cwiseAbs().maxCoeff(), 1);
        ASSERT_TRUE(tcost.passable(cm.at(r.cells[i].x(), r.cells[i].y())));
        sum += (d.x() && d.y() ? std::sqrt(2.0) : 1.0) * tcost.factor[cm.at(r.cells[i].x(), r.cells[i].y())];
      }
      EXPECT_NEAR(sum, r.cost, 1e-9 * ref);
      ++compared;
    }
  }
  EXPECT_GT(compared, 30);
  EXPECT_GT(unreachable, 0);
}

TEST(AStar, TypedFailures) {
  OccupancyGrid g = fixtures::gridFromAscii({
      "..........",
      "..####....",
      "..#..#....",
      "..####....",
      "......#...",
  });
  const Costmap cm = inflate(g, 0.01);
  AStarPlanner planner;
  const auto at = [&](int x, int y) { return cm.geometry.cellCenter({x, y}); };
  EXPECT_EQ(planner.plan(cm, {-1, 0}, at(0, 0)).status, PlanStatus::StartOutsideMap);
  EXPECT_EQ(planner.plan(cm, at(0, 0), {5, 5}).status, PlanStatus::GoalOutsideMap);
  EXPECT_EQ(planner.plan(cm, at(2, 1), at(0, 0)).status, PlanStatus::StartOccupied);
  EXPECT_EQ(planner.plan(cm, at(0, 0), at(6, 0)).status, PlanStatus::GoalOccupied);
  EXPECT_EQ(planner.plan(cm, at(0, 0), at(3, 2)).status, PlanStatus::NoPath);  // inside the box
  EXPECT_TRUE(planner.plan(cm, at(0, 0), at(9, 0)).ok());
  AStarParams tight;
  tight.max_expansions = 3;
  AStarPlanner budgeted(tight);
  EXPECT_EQ(budgeted.plan(cm, at(0, 0), at(9, 0)).status, PlanStatus::TimedOut);
}

TEST(AStar, StartInsideInscribedZoneEscapes) {
  OccupancyGrid g(geometry(60, 40), 0);
  for (int x = 0; x < 60; ++x) g.at(x, 20) = OccupancyGrid::kOccupied;
  const Costmap cm = inflate(g, 0.2);
  const Eigen::Vector2d start = cm.geometry.cellCenter({10, 22});  // 0.1 m from the wall
  ASSERT_EQ(cm.costAt(start), cost::kInscribed);
  AStarPlanner planner;
  const PlanResult r = planner.plan(cm, start, cm.geometry.cellCenter({50, 35}));
  ASSERT_TRUE(r.ok()) << toString(r.status);
  AStarParams no_escape;
  no_escape.start_escape_radius_m = 0;
  AStarPlanner strict(no_escape);
  EXPECT_EQ(strict.plan(cm, start, cm.geometry.cellCenter({50, 35})).status, PlanStatus::NoPath);
}

TEST(AStar, CostAwarePathKeepsToTheCorridorCentre) {
  // A 1.5 m wide corridor (30 cells) along x: walls at y = 0 and y = 31.
  OccupancyGrid g(geometry(120, 32), 0);
  for (int x = 0; x < 120; ++x) g.at(x, 0) = g.at(x, 31) = OccupancyGrid::kOccupied;
  InflationParams ip;
  ip.inflation_radius_m = 1.0;
  const Costmap cm = buildStaticCostmap(g, Footprint::circle(0.2), ip);
  const Eigen::Vector2d s = cm.geometry.cellCenter({2, 6}), t = cm.geometry.cellCenter({117, 6});
  AStarParams shortest;
  shortest.cost_weight = 0;
  const PlanResult hug = AStarPlanner(shortest).plan(cm, s, t);
  const PlanResult mid = AStarPlanner().plan(cm, s, t);
  ASSERT_TRUE(hug.ok() && mid.ok());
  const auto maxRowDistanceFromCentre = [](const PlanResult& r, std::size_t from, std::size_t to) {
    int worst = 0;
    for (std::size_t i = from; i < to; ++i) worst = std::max(worst, std::abs(2 * r.cells[i].y() - 31));
    return worst / 2.0;
  };
  // Along the middle third the cost-aware path is at the centre (within 2 cells).
  EXPECT_LE(maxRowDistanceFromCentre(mid, mid.cells.size() / 3, 2 * mid.cells.size() / 3), 2.0);
  EXPECT_GT(maxRowDistanceFromCentre(hug, hug.cells.size() / 3, 2 * hug.cells.size() / 3), 5.0);
  EXPECT_LT(mid.length_m, 1.15 * hug.length_m);
}

TEST(AStar, BlockedPathIsDetectedForReplanning) {
  OccupancyGrid g(geometry(80, 40), 0);
  Costmap cm = inflate(g, 0.1);
  AStarPlanner planner;
  const PlanResult r = planner.plan(cm, cm.geometry.cellCenter({2, 20}), cm.geometry.cellCenter({77, 20}));
  ASSERT_TRUE(r.ok());
  EXPECT_FALSE(isPathBlocked(r.points, cm));
  for (int y = 10; y < 30; ++y) g.at(40, y) = OccupancyGrid::kOccupied;
  cm = inflate(g, 0.1);
  const auto blocked = firstBlockedSegment(r.points, cm);
  ASSERT_TRUE(blocked.has_value());
  EXPECT_NEAR(r.cells[*blocked].x(), 40, 3);
  EXPECT_FALSE(isPathBlocked(r.points, cm, *blocked + 6));  // past the obstacle the rest is fine
  const PlanResult again = planner.plan(cm, r.points.front(), r.points.back());
  ASSERT_TRUE(again.ok());
  EXPECT_FALSE(isPathBlocked(again.points, cm));
}
