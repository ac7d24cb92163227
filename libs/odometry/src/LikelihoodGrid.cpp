#include "slamnav/odometry/LikelihoodGrid.h"

#include <algorithm>
#include <cmath>

namespace slamnav::odometry {

LikelihoodGrid::LikelihoodGrid(const Points2& points, double resolution_m, double sigma_m, double margin_m,
                               int levels)
    : res_(resolution_m) {
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(0), hi = Eigen::Vector2d::Constant(0);
  if (!points.empty()) lo = hi = points.front();
  for (const auto& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  origin_ = lo - Eigen::Vector2d::Constant(margin_m);
  // Memory guard: a point set far larger than a submap would need gigabytes;
  // coarsen the cells so one level stays within kMaxCells.
  constexpr double kMaxCells = 4e6;
  const double area = (hi.x() - lo.x() + 2 * margin_m) * (hi.y() - lo.y() + 2 * margin_m);
  res_ = std::max(res_, std::sqrt(area / kMaxCells));
  width_ = int(std::ceil((hi.x() - lo.x() + 2 * margin_m) / res_)) + 1;
  height_ = int(std::ceil((hi.y() - lo.y() + 2 * margin_m) / res_)) + 1;
  std::vector<float> base(std::size_t(width_) * std::size_t(height_), 0.f);
  // Stamp a Gaussian around every point, keeping the maximum (nearest point).
  const int r = int(std::ceil(3 * sigma_m / res_));
  std::vector<float> kernel(std::size_t((2 * r + 1) * (2 * r + 1)));
  for (int dy = -r; dy <= r; ++dy)
    for (int dx = -r; dx <= r; ++dx)
      kernel[std::size_t((dy + r) * (2 * r + 1) + dx + r)] =
          float(std::exp(-0.5 * (dx * dx + dy * dy) * res_ * res_ / (sigma_m * sigma_m)));
  for (const auto& p : points) {
    const Eigen::Vector2i c = cellOf(p);
    for (int dy = -r; dy <= r; ++dy)
      for (int dx = -r; dx <= r; ++dx) {
        const int x = c.x() + dx, y = c.y() + dy;
        if (x < 0 || y < 0 || x >= width_ || y >= height_) continue;
        float& v = base[std::size_t(y) * std::size_t(width_) + std::size_t(x)];
        v = std::max(v, kernel[std::size_t((dy + r) * (2 * r + 1) + dx + r)]);
      }
  }
  pyramid_.push_back(std::move(base));
  // Level h from h-1: the max of four blocks of 2^(h-1) cells.
  for (int h = 1; h < levels; ++h) {
    const std::vector<float>& prev = pyramid_.back();
    const int s = 1 << (h - 1);
    std::vector<float> next(prev.size(), 0.f);
    for (int y = 0; y < height_; ++y)
      for (int x = 0; x < width_; ++x) {
        float m = prev[std::size_t(y) * std::size_t(width_) + std::size_t(x)];
        if (x + s < width_) m = std::max(m, prev[std::size_t(y) * std::size_t(width_) + std::size_t(x + s)]);
        if (y + s < height_) {
          m = std::max(m, prev[std::size_t(y + s) * std::size_t(width_) + std::size_t(x)]);
          if (x + s < width_) m = std::max(m, prev[std::size_t(y + s) * std::size_t(width_) + std::size_t(x + s)]);
        }
        next[std::size_t(y) * std::size_t(width_) + std::size_t(x)] = m;
      }
    pyramid_.push_back(std::move(next));
  }
}

Eigen::Vector2i LikelihoodGrid::cellOf(const Eigen::Vector2d& p) const {
  return {int(std::floor((p.x() - origin_.x()) / res_)), int(std::floor((p.y() - origin_.y()) / res_))};
}

}  // namespace slamnav::odometry
