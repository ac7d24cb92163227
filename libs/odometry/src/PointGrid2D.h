// Internal: exact nearest-neighbour index of a 2D point set on a uniform grid
// (points sorted by cell, one offset per cell). Queries visit square rings of
// cells around the query, nearest first, and stop when the next ring cannot
// hold a closer point: the same neighbours as a k-d tree (up to exact distance
// ties), but an O(n) build and a few cells per query for the dense, locally
// linear point sets of 2D scans and maps. Squared distances are computed as
// dx*dx + dy*dy, bit for bit what nanoflann's L2 metric returns.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "slamnav/odometry/FastFloor.h"

namespace slamnav::odometry::detail {

class PointGrid2D {
 public:
  PointGrid2D() = default;

  /// `cell_m` is a speed knob only: any value gives the same answers. It grows
  /// when the points spread so far that the grid would hold more than a few
  /// cells per point (diverged poses), which bounds memory.
  PointGrid2D(const std::vector<Eigen::Vector2d>& pts, double cell_m) {
    Eigen::Vector2d lo(std::numeric_limits<double>::max(), std::numeric_limits<double>::max());
    Eigen::Vector2d hi = -lo;
    std::size_t finite = 0;
    for (const auto& p : pts)
      if (std::isfinite(p.x()) && std::isfinite(p.y())) {
        lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
        ++finite;
      }
    if (finite == 0) return;
    const double w = hi.x() - lo.x(), h = hi.y() - lo.y();
    const double max_cells = 16.0 * double(finite) + 4096.0;
    cell_ = std::max(cell_m, std::sqrt((w + cell_m) * (h + cell_m) / max_cells));
    inv_ = 1.0 / cell_;
    origin_ = lo;
    nx_ = int(std::floor(w * inv_)) + 1;
    ny_ = int(std::floor(h * inv_)) + 1;
    // Counting sort by cell; within a cell the original order is kept.
    std::vector<std::uint32_t> cell_of(pts.size(), kNone);
    start_.assign(std::size_t(nx_) * std::size_t(ny_) + 1, 0);
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const auto& p = pts[i];
      if (!(std::isfinite(p.x()) && std::isfinite(p.y()))) continue;
      const int cx = std::min(int((p.x() - origin_.x()) * inv_), nx_ - 1);
      const int cy = std::min(int((p.y() - origin_.y()) * inv_), ny_ - 1);
      cell_of[i] = std::uint32_t(cy) * std::uint32_t(nx_) + std::uint32_t(cx);
      ++start_[cell_of[i] + 1];
    }
    for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
    std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
    xy_.resize(2 * finite);
    index_.resize(finite);
    for (std::size_t i = 0; i < pts.size(); ++i) {
      if (cell_of[i] == kNone) continue;
      const std::uint32_t slot = fill[cell_of[i]]++;
      xy_[2 * slot] = pts[i].x(), xy_[2 * slot + 1] = pts[i].y();
      index_[slot] = std::uint32_t(i);
    }
  }

  bool empty() const { return index_.empty(); }

  /// The point with the smallest squared distance d2 < bound2 (false: none).
  bool nearest(double qx, double qy, double bound2, std::uint32_t& index, double& d2) const {
    Nearest r{bound2};
    visit(qx, qy, r);
    if (!r.found) return false;
    index = r.index, d2 = r.worst;
    return true;
  }

  /// knn() for a k fixed at compile time (the same answers, a cheaper search
  /// for the small k of the Gauss-Newton correspondence memo).
  template <int K>
  std::size_t knnFixed(double qx, double qy, double bound2, std::uint32_t* idx, double* d2) const {
    KnnFixed<K> r;
    for (int j = 0; j < K; ++j) r.d2[j] = bound2, r.idx[j] = 0;
    visit(qx, qy, r);
    std::size_t n = 0;
    for (; n < std::size_t(K) && r.d2[n] < bound2; ++n) idx[n] = r.idx[n], d2[n] = r.d2[n];
    return n;
  }

  /// Up to k points with d2 < bound2, ascending by distance (equal distances
  /// in visiting order); returns how many.
  std::size_t knn(double qx, double qy, std::size_t k, double bound2, std::uint32_t* idx, double* d2) const {
    Knn r{k, 0, bound2, idx, d2};
    if (k == 0) return 0;
    visit(qx, qy, r);
    return r.count;
  }

 private:
  static constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

  struct Nearest {
    double worst;
    std::uint32_t index = 0;
    bool found = false;
    double bound() const { return worst; }
    void add(double d2, std::uint32_t i) {
      if (d2 < worst) worst = d2, index = i, found = true;
    }
  };
  struct Knn {
    std::size_t k, count;
    double limit;
    std::uint32_t* idx;
    double* d2;
    double bound() const { return count == k ? d2[k - 1] : limit; }
    void add(double d, std::uint32_t i) {
      if (!(d < bound())) return;
      std::size_t j = count < k ? count++ : k - 1;
      for (; j > 0 && d2[j - 1] > d; --j) d2[j] = d2[j - 1], idx[j] = idx[j - 1];
      d2[j] = d, idx[j] = i;
    }
  };

  // Knn with k fixed: unused slots hold the bound, so bound() is the last slot.
  template <int K>
  struct KnnFixed {
    double d2[K];
    std::uint32_t idx[K];
    double bound() const { return d2[K - 1]; }
    void add(double d, std::uint32_t i) {
      int j = K - 1;  // d < d2[K - 1]: it enters; later equal distances stay behind
      for (; j > 0 && d2[j - 1] > d; --j) d2[j] = d2[j - 1], idx[j] = idx[j - 1];
      d2[j] = d, idx[j] = i;
    }
  };

  template <class R>
  void scanCell(int cx, int cy, double qx, double qy, R& r) const {
    const std::size_t c = std::size_t(cy) * std::size_t(nx_) + std::size_t(cx);
    const std::uint32_t b = start_[c], e = start_[c + 1];
    if (b == e) return;
    // Lower bound of the distance from q to the cell's rectangle.
    const double x0 = origin_.x() + cx * cell_, y0 = origin_.y() + cy * cell_;
    const double ex = std::max({0.0, x0 - qx, qx - (x0 + cell_)});
    const double ey = std::max({0.0, y0 - qy, qy - (y0 + cell_)});
    if (ex * ex + ey * ey >= r.bound()) return;
    for (std::uint32_t s = b; s < e; ++s) {
      const double dx = qx - xy_[2 * s], dy = qy - xy_[2 * s + 1];
      const double d2 = dx * dx + dy * dy;
      if (d2 < r.bound()) r.add(d2, index_[s]);
    }
  }

  template <class R>
  void visit(double qx, double qy, R& r) const {
    if (index_.empty() || !(std::isfinite(qx) && std::isfinite(qy))) return;
    const double fx = (qx - origin_.x()) * inv_, fy = (qy - origin_.y()) * inv_;
    // Far outside the grid: start at the nearest grid cell's ring distance.
    constexpr double kFar = 1e9;
    if (std::abs(fx) > kFar || std::abs(fy) > kFar) return;
    const long cx = floorToLong(fx), cy = floorToLong(fy);  // = long(std::floor(.)): |f| <= 1e9
    // Distance from q to the border of its own cell along the closest side.
    const double inner = cell_ * std::min({fx - double(cx), double(cx) + 1.0 - fx, fy - double(cy), double(cy) + 1.0 - fy});
    // Rings that do not touch the grid are skipped outright.
    const long dxg = cx < 0 ? -cx : (cx >= nx_ ? cx - nx_ + 1 : 0);
    const long dyg = cy < 0 ? -cy : (cy >= ny_ ? cy - ny_ + 1 : 0);
    const long kmax = std::max({cx, long(nx_) - 1 - cx, cy, long(ny_) - 1 - cy, 0L});
    for (long k = std::max(dxg, dyg); k <= kmax; ++k) {
      // Every cell of ring k is at least (k - 1) cells plus `inner` away.
      if (k > 0) {
        const double lb = double(k - 1) * cell_ + inner;
        if (lb * lb >= r.bound()) return;
      }
      const long y_lo = std::max(cy - k, 0L), y_hi = std::min(cy + k, long(ny_) - 1);
      const long x_lo = std::max(cx - k, 0L), x_hi = std::min(cx + k, long(nx_) - 1);
      for (long y = y_lo; y <= y_hi; ++y) {
        if (y == cy - k || y == cy + k) {
          for (long x = x_lo; x <= x_hi; ++x) scanCell(int(x), int(y), qx, qy, r);
        } else {
          if (cx - k >= 0 && cx - k < nx_) scanCell(int(cx - k), int(y), qx, qy, r);
          if (k > 0 && cx + k >= 0 && cx + k < nx_) scanCell(int(cx + k), int(y), qx, qy, r);
        }
      }
    }
  }

  double cell_ = 1.0, inv_ = 1.0;
  Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();
  int nx_ = 0, ny_ = 0;
  std::vector<std::uint32_t> start_;  ///< first slot of each cell, nx*ny + 1
  std::vector<double> xy_;            ///< points in cell order, interleaved x, y
  std::vector<std::uint32_t> index_;  ///< original index of each slot
};

}  // namespace slamnav::odometry::detail
