// A* over the 8-connected costmap graph of TraversalCost.h.
#include "slamnav/planning/AStarPlanner.h"

#include <algorithm>
#include <chrono>
#include <limits>
#include <array>
#include <cmath>

#include "BucketQueue.h"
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
  double f;
  float g;  ///< only for tie-breaking: deeper nodes first among equal f
  std::uint32_t index;
  bool operator<(const OpenEntry& o) const { return f > o.f || (f == o.f && g < o.g); }  // min-heap on f
};
}  // namespace

// Search state on a grid padded by one impassable cell on every side, so the
// inner loop needs no bounds checks: padded index = (cy + 1) * (width + 2) + cx + 1.
// Nothing is cleared or filled per search: a cell's stamp older than this
// search's "touched" stamp means its factor and g are stale, and its factor is
// read from the costmap on first touch (a 2000 x 2000 map costs nothing to start).
struct AStarPlanner::Workspace {
  static constexpr std::uint32_t kBorder = std::numeric_limits<std::uint32_t>::max();
  // One 16-byte record per cell: a neighbour costs one cache access, not three.
  struct Node {
    double g;
    float factor;         ///< step-cost factor, < 0 impassable
    std::uint32_t stamp;  ///< touched: factor valid; open: g valid too; closed: done; kBorder: padding
  };
  std::vector<Node> nodes;
  std::vector<std::uint8_t> parent_dir;
  detail::BucketQueue<OpenEntry> open_list;
  std::uint32_t touched = 0;  ///< this search's stamps: touched, touched + 1 (open), touched + 2 (closed)
  int stride = 0;
  const std::uint8_t* cells = nullptr;  ///< the costmap being searched
  const float* lut = nullptr;           ///< its cost -> factor table

  void prepare(const Costmap& map, const TraversalCost& tc) {
    const GridGeometry& geo = map.geometry;
    const std::size_t n = static_cast<std::size_t>(geo.width + 2) * (geo.height + 2);
    if (nodes.size() != n || stride != geo.width + 2 || touched >= kBorder - 8) {
      stride = geo.width + 2;
      nodes.assign(n, Node{0.0, -1.0f, 0}), parent_dir.assign(n, 0);
      for (int x = 0; x < stride; ++x) nodes[x].stamp = nodes[n - 1 - x].stamp = kBorder;
      for (int y = 0; y < geo.height + 2; ++y) nodes[y * stride].stamp = nodes[y * stride + stride - 1].stamp = kBorder;
      touched = 0;
    }
    touched += 3;
    cells = map.cells.data(), lut = tc.factor.data();
  }
  std::uint32_t padded(int cx, int cy) const { return static_cast<std::uint32_t>((cy + 1) * stride + cx + 1); }

  /// Inscribed cells within r cells of an inscribed start cost like the dearest
  /// free cell, so a robot that starts too close to an obstacle can leave.
  void openEscapeZone(const Costmap& map, const Eigen::Vector2i& start, int r) {
    const GridGeometry& geo = map.geometry;
    for (int y = std::max(0, start.y() - r); y <= std::min(geo.height - 1, start.y() + r); ++y)
      for (int x = std::max(0, start.x() - r); x <= std::min(geo.width - 1, start.x() + r); ++x) {
        const int dx = x - start.x(), dy = y - start.y();
        if (map.at(x, y) != cost::kInscribed || dx * dx + dy * dy > r * r) continue;
        Node& nd = nodes[padded(x, y)];
        nd.factor = lut[cost::kMaxNonObstacle], nd.stamp = touched;
      }
  }

  float factorAt(std::uint32_t i) {
    Node& nd = nodes[i];
    if (nd.stamp < touched) {
      nd.factor = lut[cells[(i / stride - 1) * (stride - 2) + (i % stride - 1)]];
      nd.stamp = touched;
    }
    return nd.factor;
  }
};

AStarPlanner::AStarPlanner(const AStarParams& p) : p_(p), ws_(std::make_unique<Workspace>()) {}
AStarPlanner::~AStarPlanner() = default;
AStarPlanner::AStarPlanner(AStarPlanner&&) noexcept = default;
AStarPlanner& AStarPlanner::operator=(AStarPlanner&&) noexcept = default;

namespace {
PlanResult reconstruct(const Costmap& map, const std::vector<std::uint8_t>& parent_dir, int stride,
                       const Eigen::Vector2i& start, const Eigen::Vector2i& goal) {
  PlanResult r;
  r.status = PlanStatus::Success;
  for (Eigen::Vector2i c = goal; c != start;) {
    r.cells.push_back(c);
    const int d = parent_dir[(c.y() + 1) * stride + c.x() + 1];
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
  const int escape = static_cast<int>(p_.start_escape_radius_m / geo.resolution_m);

  Workspace& ws = *ws_;
  ws.prepare(map, tc);
  if (start_cost == cost::kInscribed) ws.openEscapeZone(map, start, escape);
  const SearchOutcome out = search(ws.padded(start.x(), start.y()), ws.padded(goal.x(), goal.y()), goal);
  if (out.status != PlanStatus::Success) return fail.status = out.status, fail.expansions = out.expansions, fail;
  PlanResult r = reconstruct(map, ws.parent_dir, ws.stride, start, goal);
  r.cost = out.cost, r.expansions = out.expansions;
  return r;
}

AStarPlanner::SearchOutcome AStarPlanner::search(std::uint32_t s, std::uint32_t goal_index,
                                                 const Eigen::Vector2i& goal) {
  Workspace& ws = *ws_;
  using Node = Workspace::Node;
  const int stride = ws.stride;
  const std::uint32_t open = ws.touched + 1, closed = ws.touched + 2;
  const std::array<int, 8> offset = {1, -1, stride, -stride, stride + 1, stride - 1, -stride + 1, -stride - 1};
  const auto h = [&](std::uint32_t i) {
    return octileDistance(goal.x() + 1 - int(i % stride), goal.y() + 1 - int(i / stride));
  };
  const auto t0 = std::chrono::steady_clock::now();
  auto& nodes = ws.nodes;
  ws.factorAt(s);
  nodes[s].g = 0, nodes[s].stamp = open;
  // Largest f increase of one step: the dearest diagonal plus the heuristic's change.
  ws.open_list.reset(0.05, kSqrt2 * (1.0 + p_.cost_weight) + kSqrt2);
  ws.open_list.push({h(s), 0.0f, s});
  std::uint64_t expansions = 0;
  while (!ws.open_list.empty()) {
    const std::uint32_t i = ws.open_list.pop().index;
    if (nodes[i].stamp == closed) continue;  // stale: a consistent heuristic closes each node at its best g
    nodes[i].stamp = closed;
    if (i == goal_index) return {PlanStatus::Success, nodes[i].g, expansions};
    if ((++expansions & 1023) == 0 || expansions == p_.max_expansions) {
      const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      if (expansions == p_.max_expansions || (p_.timeout_ms > 0 && ms > p_.timeout_ms))
        return {PlanStatus::TimedOut, 0.0, expansions};
    }
    const double gi = nodes[i].g;
    std::array<float, 8> f;
    for (int d = 0; d < 8; ++d) f[d] = ws.factorAt(i + offset[d]);
    // No corner cutting: a diagonal needs both adjacent axis cells passable.
    f[4] = (f[0] < 0 || f[2] < 0) ? -1.0f : f[4];
    f[5] = (f[1] < 0 || f[2] < 0) ? -1.0f : f[5];
    f[6] = (f[0] < 0 || f[3] < 0) ? -1.0f : f[6];
    f[7] = (f[1] < 0 || f[3] < 0) ? -1.0f : f[7];
    for (int d = 0; d < 8; ++d) {
      if (f[d] < 0) continue;
      const std::uint32_t n = i + offset[d];
      Node& nd = nodes[n];
      if (nd.stamp == closed) continue;
      const double ng = gi + (d >= 4 ? kSqrt2 : 1.0) * f[d];
      if (nd.stamp == open && ng >= nd.g) continue;
      nd.g = ng, nd.stamp = open, ws.parent_dir[n] = static_cast<std::uint8_t>(d);
      ws.open_list.push({ng + h(n), static_cast<float>(ng), n});
    }
  }
  return {PlanStatus::NoPath, 0.0, expansions};
}

}  // namespace slamnav::planning
