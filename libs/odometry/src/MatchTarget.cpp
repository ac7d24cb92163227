#include "slamnav/odometry/MatchTarget.h"

#include <Eigen/Eigenvalues>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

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

namespace {
std::uint64_t nextTargetId() {
  static std::atomic<std::uint64_t> next{1};
  return next.fetch_add(1, std::memory_order_relaxed);
}
}  // namespace

MatchTarget::MatchTarget(Points2 points, double normal_radius_m, int normal_neighbours)
    : points_(std::move(points)),
      id_(nextTargetId()),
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
      id_(nextTargetId()),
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
  // The default neighbourhood (8) through the fixed-k search: the same answers, cheaper.
  const std::size_t n = k == 8 ? tree_->grid.knnFixed<8>(points_[i].x(), points_[i].y(), bound2, idx, d2)
                               : tree_->grid.knn(points_[i].x(), points_[i].y(), k, bound2, idx, d2);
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

namespace {
// The smallest double above a squared radius: a point exactly at the radius
// still pairs. Bit for bit std::nextafter(x, 1e300), without its call for the
// usual finite, non-negative x.
double justAbove(double x) {
  if (!(x >= 0.0 && x < std::numeric_limits<double>::max())) return std::nextafter(x, 1e300);
  std::uint64_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  ++bits;
  std::memcpy(&x, &bits, sizeof bits);
  return x;
}

// A remembered answer is trusted only with this much to spare (relative to
// the distances involved): far above the rounding of distances of points
// within kilometres of the origin, far below any spacing of scan points.
constexpr double kMemoSlack = 1e-9;
// A bounding search looks this much farther than asked (relative, absolute),
// so that "nothing else near" still holds after the next, small, move.
constexpr double kMemoGrow = 1.1;
constexpr double kMemoPadM = 0.02;
}  // namespace

std::optional<Neighbour> MatchTarget::nearest(const Eigen::Vector2d& q, double max_distance_m) const {
  if (!tree_) return std::nullopt;
  std::uint32_t i = 0;
  double d2 = 0;
  if (!tree_->grid.nearest(q.x(), q.y(), justAbove(max_distance_m * max_distance_m), i, d2)) return std::nullopt;
  return Neighbour{i, d2};
}

std::optional<Neighbour> MatchTarget::nearest(const Eigen::Vector2d& q, double max_distance_m,
                                              NearestMemo& memo) const {
  if (!tree_) return std::nullopt;
  const double bound2 = justAbove(max_distance_m * max_distance_m);
  if (!(std::isfinite(q.x()) && std::isfinite(q.y()))) {
    memo.state = NearestMemo::State::Empty;
    return std::nullopt;  // as the grid answers
  }
  if (memo.state == NearestMemo::State::Bounded) {
    // Every point but the candidates is at least `clear` from q.
    const double mx = q.x() - memo.qx, my = q.y() - memo.qy;
    const double clear = memo.others_m - std::sqrt(mx * mx + my * my) - kMemoSlack * (1.0 + memo.others_m);
    std::uint32_t best = 0;
    double best_d2 = std::numeric_limits<double>::infinity();
    bool tie = false;
    for (int c = 0; c < memo.count; ++c) {
      const Eigen::Vector2d& p = points_[memo.candidates[c]];
      const double dx = q.x() - p.x(), dy = q.y() - p.y();
      const double d2 = dx * dx + dy * dy;  // as the grid computes it
      if (d2 < best_d2)
        best = memo.candidates[c], best_d2 = d2, tie = false;
      else if (d2 == best_d2)
        tie = true;  // the grid's visiting order would pick one: search
    }
    if (!tie && clear > 0.0) {
      if (best_d2 < clear * clear) {  // the nearest candidate is the nearest point
        if (best_d2 < bound2) return Neighbour{best, best_d2};
        return std::nullopt;
      }
      if (clear > max_distance_m && !(best_d2 < bound2)) {
        return std::nullopt;  // nothing within the bound, candidates included
      }
    }
  }
  memo.qx = q.x(), memo.qy = q.y();
  if (memo.state == NearestMemo::State::Empty) {
    // First query (the guess): the next one usually moved too far for a bound
    // to pay; remember only where it ran.
    memo.state = NearestMemo::State::Position;
    std::uint32_t i = 0;
    double d2 = 0;
    if (!tree_->grid.nearest(q.x(), q.y(), bound2, i, d2)) return std::nullopt;
    return Neighbour{i, d2};
  }
  // The nearest points and a bound on all others, within a little more than asked.
  constexpr int K = NearestMemo::kCandidates;
  const double reach_m = kMemoGrow * max_distance_m + kMemoPadM;
  std::uint32_t idx[K + 1];
  double d2[K + 1];
  const std::size_t n = tree_->grid.knnFixed<K + 1>(q.x(), q.y(), reach_m * reach_m, idx, d2);
  memo.state = NearestMemo::State::Bounded;
  memo.count = std::uint8_t(std::min<std::size_t>(n, K));
  for (int c = 0; c < memo.count; ++c) memo.candidates[c] = idx[c];
  memo.others_m = n > std::size_t(K) ? std::sqrt(d2[K]) : reach_m;
  if (n > 0 && d2[0] < bound2) return Neighbour{idx[0], d2[0]};
  return std::nullopt;
}

const NdtGrid& MatchTarget::ndtGrid(double cell_m) const {
  std::lock_guard<std::mutex> lock(ndt_mutex_);
  auto& slot = ndt_grids_[cell_m];
  if (!slot) slot = std::make_unique<NdtGrid>(points_, cell_m);
  return *slot;
}

}  // namespace slamnav::odometry
