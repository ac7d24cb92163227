#include "slamnav/sim3d/World.h"

#include <cassert>
#include <cmath>
#include <limits>

namespace slamnav::sim3d {

World::World(std::vector<Box> boxes, std::vector<Cylinder> cylinders, std::vector<Plane> planes, double cell_size_m)
    : boxes_(std::move(boxes)), cylinders_(std::move(cylinders)), planes_(std::move(planes)), cell_m_(cell_size_m) {
  assert(cell_m_ > 0);
  std::vector<Footprint> fps;
  for (const auto& b : boxes_) fps.push_back(footprint(b));
  for (const auto& c : cylinders_) fps.push_back(footprint(c));
  if (fps.empty()) return;
  Eigen::Vector2d lo = fps[0].min, hi = fps[0].max;
  for (const auto& f : fps) {
    lo = lo.cwiseMin(f.min);
    hi = hi.cwiseMax(f.max);
  }
  origin_m_ = lo;
  nx_ = std::max(1, int(std::ceil((hi.x() - lo.x()) / cell_m_)));
  ny_ = std::max(1, int(std::ceil((hi.y() - lo.y()) / cell_m_)));
  // Two passes (count, fill) into a compressed cell -> shapes table.
  std::vector<std::uint32_t> count(std::size_t(nx_) * ny_ + 1, 0);
  auto forCells = [&](const Footprint& f, auto&& fn) {
    const int x0 = std::clamp(int((f.min.x() - lo.x()) / cell_m_), 0, nx_ - 1);
    const int x1 = std::clamp(int((f.max.x() - lo.x()) / cell_m_), 0, nx_ - 1);
    const int y0 = std::clamp(int((f.min.y() - lo.y()) / cell_m_), 0, ny_ - 1);
    const int y1 = std::clamp(int((f.max.y() - lo.y()) / cell_m_), 0, ny_ - 1);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) fn(std::size_t(y) * nx_ + x);
  };
  for (const auto& f : fps) forCells(f, [&](std::size_t c) { ++count[c + 1]; });
  cell_start_.assign(count.size(), 0);
  for (std::size_t i = 1; i < count.size(); ++i) cell_start_[i] = cell_start_[i - 1] + count[i];
  items_.resize(cell_start_.back());
  std::vector<std::uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (std::uint32_t i = 0; i < fps.size(); ++i) forCells(fps[i], [&](std::size_t c) { items_[fill[c]++] = i; });
}

void World::testCell(int cx, int cy, const Ray& ray, double& best_t, std::uint8_t& refl) const {
  const std::size_t c = std::size_t(cy) * nx_ + cx;
  const std::uint32_t nb = std::uint32_t(boxes_.size());
  for (std::uint32_t k = cell_start_[c]; k < cell_start_[c + 1]; ++k) {
    const std::uint32_t i = items_[k];
    if (i < nb) {
      if (auto t = intersect(ray, boxes_[i], best_t)) best_t = *t, refl = boxes_[i].reflectivity;
    } else if (auto t = intersect(ray, cylinders_[i - nb], best_t)) {
      best_t = *t, refl = cylinders_[i - nb].reflectivity;
    }
  }
}

std::optional<RayHit> World::castRay(const Ray& ray, double max_range_m) const {
  double best = max_range_m;
  std::uint8_t refl = 0;
  bool hit = false;
  for (const auto& p : planes_)
    if (auto t = intersect(ray, p, best)) best = *t, refl = p.reflectivity, hit = true;

  if (nx_ > 0) {
    // Clip the ray's xy projection to the grid rectangle.
    double t0 = 0, t1 = best;
    const double lo[2] = {origin_m_.x(), origin_m_.y()};
    const double hi[2] = {origin_m_.x() + nx_ * cell_m_, origin_m_.y() + ny_ * cell_m_};
    bool inside = true;
    for (int a = 0; a < 2 && inside; ++a) {
      const double o = ray.origin[a], d = ray.dir[a];
      if (std::abs(d) < 1e-15) {
        inside = o >= lo[a] && o <= hi[a];
        continue;
      }
      double ta = (lo[a] - o) / d, tb = (hi[a] - o) / d;
      if (ta > tb) std::swap(ta, tb);
      t0 = std::max(t0, ta);
      t1 = std::min(t1, tb);
      inside = t0 <= t1;
    }
    if (inside) {
      const Eigen::Vector3d start = ray.origin + t0 * ray.dir;
      int cx = std::clamp(int((start.x() - lo[0]) / cell_m_), 0, nx_ - 1);
      int cy = std::clamp(int((start.y() - lo[1]) / cell_m_), 0, ny_ - 1);
      const double inf = std::numeric_limits<double>::infinity();
      const int sx = ray.dir.x() > 0 ? 1 : -1, sy = ray.dir.y() > 0 ? 1 : -1;
      const double dtx = std::abs(ray.dir.x()) > 1e-15 ? cell_m_ / std::abs(ray.dir.x()) : inf;
      const double dty = std::abs(ray.dir.y()) > 1e-15 ? cell_m_ / std::abs(ray.dir.y()) : inf;
      auto nextBoundary = [&](int c, int s, double o, double d, double l) {
        if (std::abs(d) <= 1e-15) return inf;
        const double edge = l + (c + (s > 0 ? 1 : 0)) * cell_m_;
        return (edge - o) / d;
      };
      double tx = nextBoundary(cx, sx, ray.origin.x(), ray.dir.x(), lo[0]);
      double ty = nextBoundary(cy, sy, ray.origin.y(), ray.dir.y(), lo[1]);
      const double before = best;
      while (true) {
        testCell(cx, cy, ray, best, refl);
        const double t_exit = std::min(tx, ty);
        if (best <= t_exit || t_exit > t1) break;  // nearest hit lies in this cell, or ray leaves the grid
        if (tx < ty) {
          cx += sx, tx += dtx;
          if (cx < 0 || cx >= nx_) break;
        } else {
          cy += sy, ty += dty;
          if (cy < 0 || cy >= ny_) break;
        }
      }
      hit = hit || best < before;
    }
  }
  if (!hit) return std::nullopt;
  return RayHit{best, refl};
}

}  // namespace slamnav::sim3d
