#include "slamnav/odometry/MatchTarget.h"

#include <Eigen/Eigenvalues>
#include <cassert>
#include <cmath>
#include <cstdint>

#include "PointGrid2D.h"

namespace slamnav::odometry {

namespace {
// Normal of a neighbourhood: the eigenvector of the smallest covariance
// eigenvalue, accepted when the points spread along a line (ratio test).
Eigen::Vector2d pcaNormal(const Points2& pts, const std::uint32_t* idx, std::size_t n) {
  if (n < 3) return Eigen::Vector2d::Zero();
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (std::size_t k = 0; k < n; ++k) mean += pts[idx[k]];
  mean /= double(n);
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::Vector2d d = pts[idx[k]] - mean;
    cov += d * d.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(cov);
  if (es.eigenvalues()(1) <= 0 || es.eigenvalues()(0) > 0.1 * es.eigenvalues()(1))
    return Eigen::Vector2d::Zero();
  return es.eigenvectors().col(0).normalized();
}
}  // namespace

// Cell of the grid index: any value gives the same neighbours; this one suits
// 5 cm voxels, pairing distances of 0.15-2 m and 0.5 m normal neighbourhoods.
constexpr double kIndexCellM = 0.2;

struct MatchTarget::Tree {
  detail::PointGrid2D grid;
  explicit Tree(const Points2& p) : grid(p, kIndexCellM) {}
};

MatchTarget::MatchTarget(Points2 points, double normal_radius_m, int normal_neighbours)
    : points_(std::move(points)),
      normal_radius_m_(normal_radius_m),
      normal_neighbours_(normal_neighbours),
      normals_(points_.size(), Eigen::Vector2d::Zero()) {
  if (points_.empty()) return;
  tree_ = std::make_unique<Tree>(points_);
  lazy_ = std::make_unique<std::atomic<std::uint8_t>[]>(points_.size());  // value-initialised: 0
}

MatchTarget::MatchTarget(Points2 points, std::vector<Eigen::Vector2d> normals, double normal_radius_m,
                         int normal_neighbours)
    : points_(std::move(points)),
      normal_radius_m_(normal_radius_m),
      normal_neighbours_(normal_neighbours),
      normals_(std::move(normals)) {
  assert(normals_.size() == points_.size());
  if (points_.empty()) return;
  tree_ = std::make_unique<Tree>(points_);
  for (std::size_t i = 0; i < points_.size(); ++i)
    if (normals_[i].hasNaN()) normals_[i] = pointNormal(i);
}

Eigen::Vector2d MatchTarget::pointNormal(std::size_t i) const {
  // k nearest within the radius (a point exactly at it included), nearest first.
  const std::size_t k = std::min<std::size_t>(std::max(normal_neighbours_, 3), points_.size());
  constexpr std::size_t kStack = 64;
  std::uint32_t idx_stack[kStack];
  double d2_stack[kStack];
  std::vector<std::uint32_t> idx_heap;
  std::vector<double> d2_heap;
  std::uint32_t* idx = idx_stack;
  double* d2 = d2_stack;
  if (k > kStack) {
    idx_heap.resize(k), d2_heap.resize(k);
    idx = idx_heap.data(), d2 = d2_heap.data();
  }
  const double bound2 = std::nextafter(normal_radius_m_ * normal_radius_m_, 1e300);
  const std::size_t n = tree_->grid.knn(points_[i].x(), points_[i].y(), k, bound2, idx, d2);
  return pcaNormal(points_, idx, n);
}

Eigen::Vector2d MatchTarget::computeLazyNormal(std::size_t i) const {
  const Eigen::Vector2d n = pointNormal(i);
  // The first thread to claim the slot stores it; any other returns its own
  // (identical) copy without writing.
  std::uint8_t expected = 0;
  if (lazy_[i].compare_exchange_strong(expected, 1, std::memory_order_acq_rel)) {
    normals_[i] = n;
    lazy_[i].store(kReady, std::memory_order_release);
  }
  return n;
}

std::size_t MatchTarget::normalsComputed() const {
  if (!lazy_) return points_.size();
  std::size_t n = 0;
  for (std::size_t i = 0; i < points_.size(); ++i) n += lazy_[i].load(std::memory_order_acquire) == kReady;
  return n;
}

MatchTarget::~MatchTarget() = default;

std::optional<Neighbour> MatchTarget::nearest(const Eigen::Vector2d& q, double max_distance_m) const {
  if (!tree_) return std::nullopt;
  // Just beyond the radius so that a point exactly at it still pairs.
  std::uint32_t i = 0;
  double d2 = 0;
  if (!tree_->grid.nearest(q.x(), q.y(), std::nextafter(max_distance_m * max_distance_m, 1e300), i, d2))
    return std::nullopt;
  return Neighbour{i, d2};
}

const NdtGrid& MatchTarget::ndtGrid(double cell_m) const {
  std::lock_guard<std::mutex> lock(ndt_mutex_);
  auto& slot = ndt_grids_[cell_m];
  if (!slot) slot = std::make_unique<NdtGrid>(points_, cell_m);
  return *slot;
}

}  // namespace slamnav::odometry
