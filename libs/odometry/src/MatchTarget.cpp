#include "slamnav/odometry/MatchTarget.h"

#include <Eigen/Eigenvalues>
#include <cassert>
#include <cmath>
#include <nanoflann.hpp>

namespace slamnav::odometry {

namespace {
struct CloudAdaptor {
  const Points2* pts;
  std::size_t kdtree_get_point_count() const { return pts->size(); }
  double kdtree_get_pt(std::size_t i, std::size_t d) const { return (*pts)[i][int(d)]; }
  template <class B>
  bool kdtree_get_bbox(B&) const { return false; }
};
// Nearest point within a radius: the search starts with the radius as its
// bound, so subtrees farther than it are never visited (a plain 1-NN result
// set starts unbounded and explores far more when nothing is close).
struct NearestWithin {
  double worst;
  std::size_t index = 0;
  bool found = false;
  explicit NearestWithin(double radius2) : worst(radius2) {}
  std::size_t size() const { return found ? 1 : 0; }
  bool full() const { return true; }
  bool addPoint(double d2, std::size_t i) {
    if (d2 < worst) worst = d2, index = i, found = true;
    return true;
  }
  double worstDist() const { return worst; }
};
using KdTree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, CloudAdaptor>,
                                                   CloudAdaptor, 2, std::size_t>;

// Normal of a neighbourhood: the eigenvector of the smallest covariance
// eigenvalue, accepted when the points spread along a line (ratio test).
Eigen::Vector2d pcaNormal(const Points2& pts, const std::vector<std::size_t>& idx, std::size_t n) {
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

struct MatchTarget::Tree {
  CloudAdaptor adaptor;
  KdTree index;
  explicit Tree(const Points2* p) : adaptor{p}, index(2, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(10)) {
    index.buildIndex();
  }
};

MatchTarget::MatchTarget(Points2 points, double normal_radius_m, int normal_neighbours)
    : points_(std::move(points)), normals_(points_.size(), Eigen::Vector2d::Zero()) {
  if (points_.empty()) return;
  tree_ = std::make_unique<Tree>(&points_);
  computeNormals(normal_radius_m, normal_neighbours, false);
}

MatchTarget::MatchTarget(Points2 points, std::vector<Eigen::Vector2d> normals, double normal_radius_m,
                         int normal_neighbours)
    : points_(std::move(points)), normals_(std::move(normals)) {
  assert(normals_.size() == points_.size());
  if (points_.empty()) return;
  tree_ = std::make_unique<Tree>(&points_);
  computeNormals(normal_radius_m, normal_neighbours, true);
}

void MatchTarget::computeNormals(double normal_radius_m, int normal_neighbours, bool only_nan) {
  const std::size_t k = std::min<std::size_t>(std::max(normal_neighbours, 3), points_.size());
  std::vector<std::size_t> idx(k);
  std::vector<double> d2(k);
  const double r2 = normal_radius_m * normal_radius_m;
  for (std::size_t i = 0; i < points_.size(); ++i) {
    if (only_nan && !normals_[i].hasNaN()) continue;
    // k nearest within the radius: the bound prunes the search from the start.
    nanoflann::KNNResultSet<double, std::size_t> rs(k);
    rs.init(idx.data(), d2.data());
    d2[k - 1] = std::nextafter(r2, 1e300);
    tree_->index.findNeighbors(rs, points_[i].data(), nanoflann::SearchParams(32, 0, true));
    const std::size_t n = rs.size();
    normals_[i] = pcaNormal(points_, idx, n);
  }
}

MatchTarget::~MatchTarget() = default;

std::optional<Neighbour> MatchTarget::nearest(const Eigen::Vector2d& q, double max_distance_m) const {
  if (!tree_) return std::nullopt;
  // Just beyond the radius so that a point exactly at it still pairs.
  NearestWithin rs(std::nextafter(max_distance_m * max_distance_m, 1e300));
  tree_->index.findNeighbors(rs, q.data(), nanoflann::SearchParams(32, 0, false));
  if (!rs.found) return std::nullopt;
  return Neighbour{rs.index, rs.worst};
}

const NdtGrid& MatchTarget::ndtGrid(double cell_m) const {
  std::lock_guard<std::mutex> lock(ndt_mutex_);
  auto& slot = ndt_grids_[cell_m];
  if (!slot) slot = std::make_unique<NdtGrid>(points_, cell_m);
  return *slot;
}

}  // namespace slamnav::odometry
