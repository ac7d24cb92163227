// Normal-distributions grid of a 2D point set (Biber & Strasser, IROS 2003):
// each cell of edge cell_m holds the mean and inverse covariance of its points.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "slamnav/odometry/Scan.h"

namespace slamnav::odometry {

class NdtGrid {
 public:
  struct Cell {
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    Eigen::Matrix2d information = Eigen::Matrix2d::Zero();  ///< regularised inverse covariance
  };

  /// Cells with fewer than `min_points` points are left out. Covariance
  /// eigenvalues are floored at `min_eigen_ratio` of the largest (a wall's
  /// cell is nearly singular; Magnusson's 3D-NDT thesis, sec. 6.2) and at
  /// (cell_m / 20)^2, so that a wall pulls points from a useful distance.
  NdtGrid(const Points2& points, double cell_m, int min_points = 3, double min_eigen_ratio = 0.05);

  double cellSize() const { return cell_m_; }
  std::size_t size() const { return cells_.size(); }
  /// Cell at integer indices, or nullptr.
  const Cell* cell(std::int32_t ix, std::int32_t iy) const;
  std::int32_t index(double coord) const;

 private:
  static std::uint64_t key(std::int32_t ix, std::int32_t iy) {
    return (std::uint64_t(std::uint32_t(ix)) << 32) | std::uint32_t(iy);
  }
  double cell_m_;
  std::vector<Cell> cells_;
  std::unordered_map<std::uint64_t, std::uint32_t> lookup_;
};

}  // namespace slamnav::odometry
