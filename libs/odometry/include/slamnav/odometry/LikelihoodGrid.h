// A likelihood field of a point set, exp(-d^2 / 2 sigma^2) with d the distance
// to the nearest point, plus its max-pyramid: level h holds the maximum over
// the 2^h x 2^h cells starting at each cell (upper bounds for branch-and-bound,
// Hess et al., "Real-time loop closure in 2D LIDAR SLAM", ICRA 2016, sec. V).
#pragma once

#include <Eigen/Core>
#include <memory>

#include "slamnav/odometry/FastFloor.h"
#include "slamnav/odometry/Scan.h"

namespace slamnav::odometry {

class LikelihoodGrid {
 public:
  /// Covers the points' bounding box grown by `margin_m`; the cell grows beyond
  /// `resolution_m` when needed to keep a level under 4 million cells.
  LikelihoodGrid(const Points2& points, double resolution_m, double sigma_m, double margin_m, int levels);

  double resolution() const { return res_; }
  int levels() const { return levels_; }
  /// Cell of a target-frame point (may lie outside the grid). Inline: the
  /// correlative search asks it for every point at every yaw.
  Eigen::Vector2i cellOf(const Eigen::Vector2d& p) const {
    return {detail::floorToInt((p.x() - origin_.x()) / res_), detail::floorToInt((p.y() - origin_.y()) / res_)};
  }
  /// Value at level h for cell (ix, iy); 0 outside.
  float at(int h, int ix, int iy) const {
    if (unsigned(ix) >= unsigned(width_) || unsigned(iy) >= unsigned(height_)) return 0.f;
    return level(h)[std::size_t(iy) * std::size_t(width_) + std::size_t(ix)];
  }
  /// Row-major cells of level h (width() x height()).
  const float* level(int h) const { return data_.get() + std::size_t(h) * plane_; }
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  double res_;
  Eigen::Vector2d origin_;
  int width_ = 0, height_ = 0, levels_ = 0;
  std::size_t plane_ = 0;
  // All levels in one block, shared by copies (a grid is immutable once built).
  std::shared_ptr<float[]> data_;
};

}  // namespace slamnav::odometry
