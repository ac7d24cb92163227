#include "slamnav/odometry/LikelihoodGrid.h"

#include <algorithm>
#include <cmath>
#include <vector>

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
  levels_ = std::max(levels, 1);
  plane_ = std::size_t(width_) * std::size_t(height_);
  const std::size_t W = std::size_t(width_);
  // One uninitialised block for every level: only the base needs zeros (the
  // other levels are written in full below).
  data_ = std::shared_ptr<float[]>(new float[plane_ * std::size_t(levels_)]);
  float* base = data_.get();
  std::fill_n(base, plane_, 0.f);
  // Stamp a Gaussian around every point, keeping the maximum (nearest point).
  const int r = int(std::ceil(3 * sigma_m / res_));
  std::vector<float> kernel(std::size_t((2 * r + 1) * (2 * r + 1)));
  for (int dy = -r; dy <= r; ++dy)
    for (int dx = -r; dx <= r; ++dx)
      kernel[std::size_t((dy + r) * (2 * r + 1) + dx + r)] =
          float(std::exp(-0.5 * (dx * dx + dy * dy) * res_ * res_ / (sigma_m * sigma_m)));
  const int k = 2 * r + 1;
  // Points in one cell stamp the same kernel (the max is idempotent): stamp
  // each cell once. The mask lives in level 1's storage, written in full below.
  std::vector<unsigned char> own_mask;
  unsigned char* stamped = nullptr;
  if (levels_ > 1) {
    stamped = reinterpret_cast<unsigned char*>(data_.get() + plane_);
  } else {
    own_mask.resize(plane_);
    stamped = own_mask.data();
  }
  std::fill_n(stamped, plane_, static_cast<unsigned char>(0));
  for (const auto& p : points) {
    const Eigen::Vector2i c = cellOf(p);
    if (unsigned(c.x()) < unsigned(width_) && unsigned(c.y()) < unsigned(height_)) {
      unsigned char& done = stamped[std::size_t(c.y()) * W + std::size_t(c.x())];
      if (done) continue;
      done = 1;
    }
    const int x0 = std::max(c.x() - r, 0), x1 = std::min(c.x() + r, width_ - 1);
    const int y0 = std::max(c.y() - r, 0), y1 = std::min(c.y() + r, height_ - 1);
    for (int y = y0; y <= y1; ++y) {
      float* row = base + std::size_t(y) * W;
      const float* kr = kernel.data() + std::size_t((y - c.y() + r) * k);  // kernel row; column x - c.x() + r
      for (int x = x0; x <= x1; ++x) row[x] = std::max(row[x], kr[x - c.x() + r]);
    }
  }
  // Level h from h-1: the max of four blocks of 2^(h-1) cells, in one pass
  // per level (rows y and y + s of level h-1 into row y of level h; the max is
  // exact, so any grouping gives the same values).
  for (int h = 1; h < levels_; ++h) {
    const float* prev = data_.get() + std::size_t(h - 1) * plane_;
    float* cur = data_.get() + std::size_t(h) * plane_;
    const int s = 1 << (h - 1);
    const int n = std::max(width_ - s, 0);
    const int m = std::max(height_ - s, 0);
    for (int y = 0; y < height_; ++y) {
      const float* a = prev + std::size_t(y) * W;
      float* out = cur + std::size_t(y) * W;
      if (y < m) {
        const float* b = prev + std::size_t(y + s) * W;
        for (int x = 0; x < n; ++x) out[x] = std::max(std::max(a[x], a[x + s]), std::max(b[x], b[x + s]));
        for (int x = n; x < width_; ++x) out[x] = std::max(a[x], b[x]);
      } else {
        for (int x = 0; x < n; ++x) out[x] = std::max(a[x], a[x + s]);
        for (int x = n; x < width_; ++x) out[x] = a[x];
      }
    }
  }
}

}  // namespace slamnav::odometry
