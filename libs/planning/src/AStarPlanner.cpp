// A* over the 8-connected costmap graph of TraversalCost.h.
#include "slamnav/planning/AStarPlanner.h"

#include <algorithm>
#include <chrono>
#include <limits>
#include <queue>

#include "slamnav/planning/TraversalCost.h"

namespace slamnav::planning {

std::string toString(PlanStatus s) {
  switch (s) {
    case PlanStatus::Success: return "success";
    case PlanStatus::StartOutsideMap: return "start outside the map";
    case PlanStatus::GoalOutsideMap: return "goal outside the map";
    case PlanStatus::StartOccupied: return "start occupied";
    case PlanStatus::GoalOccupied: return "goal occupied";
    case PlanStatus::NoPath: return "no path";
    case PlanStatus::TimedOut: return "timed out";
  }
  return "?";
}

namespace {
struct OpenEntry {
  double f, g;
  std::uint32_t index;
  bool operator<(const OpenEntry& o) const { return f > o.f || (f == o.f && g < o.g); }  // min-heap on f, deeper first
};
}  // namespace

struct AStarPlanner::Workspace {
  std::vector<double> g;
  std::vector<std::uint32_t> stamp;  ///< == open_stamp: g valid; == open_stamp + 1: closed
  std::vector<std::uint8_t> parent_dir;
  std::vector<OpenEntry> heap;
  std::uint32_t open_stamp = 0;

  void prepare(std::size_t n) {
    if (g.size() != n) {
      g.assign(n, 0.0), stamp.assign(n, 0), parent_dir.assign(n, 0);
      open_stamp = 0;
    }
    if (open_stamp >= std::numeric_limits<std::uint32_t>::max() - 4) {
      std::fill(stamp.begin(), stamp.end(), 0);
      open_stamp = 0;
    }
    open_stamp += 2;
    heap.clear();
  }
};

AStarPlanner::AStarPlanner(const AStarParams& p) : p_(p), ws_(std::make_unique<Workspace>()) {}
AStarPlanner::~AStarPlanner() = default;
AStarPlanner::AStarPlanner(AStarPlanner&&) noexcept = default;
AStarPlanner& AStarPlanner::operator=(AStarPlanner&&) noexcept = default;

namespace {
// Step-cost factor of entering cell c, with the escape zone around an inscribed start.
struct CellFactor {
  const TraversalCost& tc;
  const Costmap& map;
  Eigen::Vector2i start;
  int escape_r2;  ///< squared escape radius in cells; -1 = no escape zone
  double operator()(int cx, int cy) const {
    const std::uint8_t c = map.at(cx, cy);
    if (c == cost::kInscribed && escape_r2 >= 0) {
      const int dx = cx - start.x(), dy = cy - start.y();
      if (dx * dx + dy * dy <= escape_r2) return tc.factor[cost::kMaxNonObstacle];
    }
    return tc.factor[c];
  }
};

PlanResult reconstruct(const Costmap& map, const std::vector<std::uint8_t>& parent_dir, const Eigen::Vector2i& start,
                       const Eigen::Vector2i& goal) {
  PlanResult r;
  r.status = PlanStatus::Success;
  for (Eigen::Vector2i c = goal; c != start;) {
    r.cells.push_back(c);
    const int d = parent_dir[map.geometry.index(c)];
    c -= Eigen::Vector2i(kNeighbourDx[d], kNeighbourDy[d]);
  }
  r.cells.push_back(start);
  std::reverse(r.cells.begin(), r.cells.end());
  for (const auto& c : r.cells) r.points.push_back(map.geometry.cellCenter(c));
  for (std::size_t i = 1; i < r.points.size(); ++i) r.length_m += (r.points[i] - r.points[i - 1]).norm();
  return r;
}
}  // namespace

PlanResult AStarPlanner::plan(const Costmap& map, const Eigen::Vector2d& start_map, const Eigen::Vector2d& goal_map) {
  const GridGeometry& geo = map.geometry;
  const Eigen::Vector2i start = geo.worldToCell(start_map), goal = geo.worldToCell(goal_map);
  PlanResult fail;
  if (!geo.inBounds(start)) return fail.status = PlanStatus::StartOutsideMap, fail;
  if (!geo.inBounds(goal)) return fail.status = PlanStatus::GoalOutsideMap, fail;
  const TraversalCost tc(p_.cost_weight, p_.allow_unknown);
  const std::uint8_t start_cost = map.at(start.x(), start.y());
  if (start_cost == cost::kLethal) return fail.status = PlanStatus::StartOccupied, fail;
  if (!tc.passable(map.at(goal.x(), goal.y()))) return fail.status = PlanStatus::GoalOccupied, fail;
  const int escape_cells = static_cast<int>(p_.start_escape_radius_m / geo.resolution_m);
  const CellFactor factor{tc, map, start, start_cost == cost::kInscribed ? escape_cells * escape_cells : -1};

  Workspace& ws = *ws_;
  ws.prepare(geo.cellCount());
  const std::uint32_t open = ws.open_stamp, closed = open + 1;
  const auto h = [&](int cx, int cy) { return octileDistance(goal.x() - cx, goal.y() - cy); };
  const auto t0 = std::chrono::steady_clock::now();
  const std::size_t s = geo.index(start), gi = geo.index(goal);
  ws.g[s] = 0, ws.stamp[s] = open;
  ws.heap.push_back({h(start.x(), start.y()), 0.0, static_cast<std::uint32_t>(s)});
  std::uint64_t expansions = 0;
  while (!ws.heap.empty()) {
    std::pop_heap(ws.heap.begin(), ws.heap.end());
    const OpenEntry e = ws.heap.back();
    ws.heap.pop_back();
    if (ws.stamp[e.index] == closed || e.g > ws.g[e.index]) continue;  // stale entry
    ws.stamp[e.index] = closed;
    if (e.index == gi) {
      PlanResult r = reconstruct(map, ws.parent_dir, start, goal);
      r.cost = e.g, r.expansions = expansions;
      return r;
    }
    if (++expansions % 1024 == 0 || (p_.max_expansions && expansions >= p_.max_expansions)) {
      const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      if ((p_.max_expansions && expansions >= p_.max_expansions) || (p_.timeout_ms > 0 && ms > p_.timeout_ms)) {
        fail.status = PlanStatus::TimedOut, fail.expansions = expansions;
        return fail;
      }
    }
    const int cx = static_cast<int>(e.index % geo.width), cy = static_cast<int>(e.index / geo.width);
    for (int d = 0; d < 8; ++d) {
      const int nx = cx + kNeighbourDx[d], ny = cy + kNeighbourDy[d];
      if (!geo.inBounds(nx, ny)) continue;
      const double f = factor(nx, ny);
      if (f < 0) continue;
      const bool diagonal = d >= 4;
      if (diagonal && (factor(nx, cy) < 0 || factor(cx, ny) < 0)) continue;  // no corner cutting
      const std::size_t n = geo.index(nx, ny);
      if (ws.stamp[n] == closed) continue;
      const double ng = e.g + (diagonal ? kSqrt2 : 1.0) * f;
      if (ws.stamp[n] == open && ng >= ws.g[n]) continue;
      ws.g[n] = ng, ws.stamp[n] = open, ws.parent_dir[n] = static_cast<std::uint8_t>(d);
      ws.heap.push_back({ng + h(nx, ny), ng, static_cast<std::uint32_t>(n)});
      std::push_heap(ws.heap.begin(), ws.heap.end());
    }
  }
  fail.status = PlanStatus::NoPath, fail.expansions = expansions;
  return fail;
}

}  // namespace slamnav::planning
