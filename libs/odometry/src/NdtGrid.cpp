#include "slamnav/odometry/NdtGrid.h"

#include <Eigen/Eigenvalues>
#include <cmath>

namespace slamnav::odometry {

std::int32_t NdtGrid::index(double coord) const {
  return static_cast<std::int32_t>(std::floor(coord / cell_m_));
}

NdtGrid::NdtGrid(const Points2& points, double cell_m, int min_points, double min_eigen_ratio)
    : cell_m_(cell_m) {
  struct Acc {
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    Eigen::Matrix2d sum2 = Eigen::Matrix2d::Zero();
    int n = 0;
  };
  std::unordered_map<std::uint64_t, Acc> acc;
  acc.reserve(points.size());
  for (const auto& p : points) {
    Acc& a = acc[key(index(p.x()), index(p.y()))];
    a.sum += p;
    a.sum2 += p * p.transpose();
    ++a.n;
  }
  cells_.reserve(acc.size());
  for (const auto& [k, a] : acc) {
    if (a.n < min_points) continue;
    Cell c;
    c.mean = a.sum / a.n;
    Eigen::Matrix2d cov = (a.sum2 - a.n * c.mean * c.mean.transpose()) / (a.n - 1);
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(cov);
    Eigen::Vector2d ev = es.eigenvalues();
    const double floor = std::max(min_eigen_ratio * ev(1), std::pow(cell_m / 20.0, 2));
    ev = ev.cwiseMax(floor);
    c.information = es.eigenvectors() * ev.cwiseInverse().asDiagonal() * es.eigenvectors().transpose();
    lookup_.emplace(k, static_cast<std::uint32_t>(cells_.size()));
    cells_.push_back(c);
  }
}

const NdtGrid::Cell* NdtGrid::cell(std::int32_t ix, std::int32_t iy) const {
  const auto it = lookup_.find(key(ix, iy));
  return it == lookup_.end() ? nullptr : &cells_[it->second];
}

}  // namespace slamnav::odometry
