#include "slamnav/sim/OptimalPath.h"

#include <mrpt/maps/COccupancyGridMap2D.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

#include "slamnav/sim/WorldMap.h"

namespace slamnav::sim {
namespace {

constexpr double kInf = 1e20;

// 1D squared distance transform of f (cells^2) into d; Felzenszwalb & Huttenlocher, Alg. 1.
void distance1d(const std::vector<double>& f, std::vector<double>& d, std::vector<int>& v, std::vector<double>& z) {
  const int n = static_cast<int>(f.size());
  const auto meet = [&](int q, int p) { return ((f[q] + 1.0 * q * q) - (f[p] + 1.0 * p * p)) / (2.0 * (q - p)); };
  int k = 0;
  v[0] = 0;
  z[0] = -kInf;
  z[1] = kInf;
  for (int q = 1; q < n; ++q) {
    double s = meet(q, v[k]);
    while (s <= z[k]) s = meet(q, v[--k]);
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = kInf;
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[k + 1] < q) ++k;
    d[q] = 1.0 * (q - v[k]) * (q - v[k]) + f[v[k]];
  }
}

// True when every sample of the segment a-b (half-cell steps) lies in a passable cell.
template <class Passable>
bool lineOfSight(const WorldMap& world, const Passable& passable, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const double step = 0.5 * world.resolution();
  const int n = static_cast<int>((b - a).norm() / step) + 1;
  for (int i = 1; i < n; ++i) {
    const Eigen::Vector2d p = a + (b - a) * (static_cast<double>(i) / n);
    if (!passable(world.grid().x2idx(p.x()), world.grid().y2idx(p.y()))) return false;
  }
  return true;
}

// Greedy string pulling: from each kept vertex, jump to the farthest cell still in sight.
template <class Passable>
std::vector<Eigen::Vector2d> pullTaut(const WorldMap& world, const Passable& passable,
                                      const std::vector<Eigen::Vector2d>& cells) {
  std::vector<Eigen::Vector2d> out = {cells.front()};
  size_t i = 0;
  while (i + 1 < cells.size()) {
    size_t j = i + 1;
    while (j + 1 < cells.size() && lineOfSight(world, passable, cells[i], cells[j + 1])) ++j;
    out.push_back(cells[j]);
    i = j;
  }
  return out;
}

}  // namespace

std::vector<float> obstacleDistance(const WorldMap& world) {
  const int nx = world.sizeX(), ny = world.sizeY();
  std::vector<double> g(static_cast<size_t>(nx) * ny);
  for (int y = 0; y < ny; ++y)
    for (int x = 0; x < nx; ++x) g[y * nx + x] = world.isFree(x, y) ? kInf : 0.0;
  const int n = std::max(nx, ny);
  std::vector<double> f(n), d(n), z(n + 1);
  std::vector<int> v(n);
  for (int x = 0; x < nx; ++x) {  // columns
    f.resize(ny); d.resize(ny);
    for (int y = 0; y < ny; ++y) f[y] = g[y * nx + x];
    distance1d(f, d, v, z);
    for (int y = 0; y < ny; ++y) g[y * nx + x] = d[y];
  }
  for (int y = 0; y < ny; ++y) {  // rows
    f.assign(g.begin() + y * nx, g.begin() + (y + 1) * nx);
    d.resize(nx);
    distance1d(f, d, v, z);
    for (int x = 0; x < nx; ++x) g[y * nx + x] = std::sqrt(d[x]) * world.resolution();
  }
  return std::vector<float>(g.begin(), g.end());
}

std::optional<OptimalPath> shortestGridPath(const WorldMap& world, const std::vector<float>& distance, double radius_m,
                                            const Eigen::Vector2d& from, const Eigen::Vector2d& to,
                                            double snap_start_m) {
  const auto& grid = world.grid();
  const int nx = world.sizeX(), ny = world.sizeY();
  const double res = world.resolution();
  const auto passable = [&](int x, int y) {
    return x >= 0 && y >= 0 && x < nx && y < ny && distance[y * nx + x] - 0.5 * res >= radius_m;
  };
  int sx = grid.x2idx(from.x()), sy = grid.y2idx(from.y());
  const int gx = grid.x2idx(to.x()), gy = grid.y2idx(to.y());
  double snap_m = 0;
  if (!passable(sx, sy) && snap_start_m > 0) {
    // The nearest passable cell centre within snap_start_m (exhaustive over the square).
    const int r = static_cast<int>(std::ceil(snap_start_m / res));
    double best = std::numeric_limits<double>::infinity();
    int bx = sx, by = sy;
    for (int y = sy - r; y <= sy + r; ++y)
      for (int x = sx - r; x <= sx + r; ++x) {
        if (!passable(x, y)) continue;
        const double d = (world.cellCenter(x, y) - from).norm();
        if (d < best && d <= snap_start_m) best = d, bx = x, by = y;
      }
    if (std::isfinite(best)) sx = bx, sy = by, snap_m = best;
  }
  if (!passable(sx, sy) || !passable(gx, gy)) return std::nullopt;
  std::vector<double> cost(distance.size(), std::numeric_limits<double>::infinity());
  std::vector<int> parent(distance.size(), -1);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  const int start = sy * nx + sx, goal = gy * nx + gx;
  cost[start] = 0;
  open.push({0, start});
  static const int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1}, kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  while (!open.empty()) {
    const auto [c, i] = open.top();
    open.pop();
    if (c > cost[i]) continue;
    if (i == goal) break;
    const int x = i % nx, y = i / nx;
    for (int k = 0; k < 8; ++k) {
      const int x2 = x + kDx[k], y2 = y + kDy[k];
      if (!passable(x2, y2)) continue;
      const double c2 = c + (k < 4 ? res : res * M_SQRT2);
      const int j = y2 * nx + x2;
      if (c2 < cost[j]) {
        cost[j] = c2;
        parent[j] = i;
        open.push({c2, j});
      }
    }
  }
  if (!std::isfinite(cost[goal])) return std::nullopt;
  OptimalPath path;
  path.grid_length_m = cost[goal];
  std::vector<Eigen::Vector2d> cells;
  for (int i = goal; i != -1; i = parent[i]) cells.push_back(world.cellCenter(i % nx, i / nx));
  std::reverse(cells.begin(), cells.end());
  path.cells = pullTaut(world, passable, cells);
  for (size_t i = 1; i < path.cells.size(); ++i) path.length_m += (path.cells[i] - path.cells[i - 1]).norm();
  if (snap_m > 0) {
    path.cells.insert(path.cells.begin(), from);
    path.length_m += snap_m, path.grid_length_m += snap_m;
  }
  return path;
}

}  // namespace slamnav::sim
