// The reference side of a scan match: a point set (a local map or a submap
// around a loop candidate) with an exact nearest-neighbour index (a uniform grid,
// the same neighbours as a k-d tree), per-point normals and, on demand, NDT
// grids. Built once, matched against many times (thread-safe for reads).
#pragma once

#include <Eigen/Core>
#include <atomic>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>

#include "slamnav/odometry/NdtGrid.h"
#include "slamnav/odometry/Scan.h"

namespace slamnav::odometry {

struct Neighbour {
  std::size_t index = 0;
  double distance2 = 0.0;  ///< squared distance, m^2
};

class MatchTarget {
 public:
  /// Normals come from the PCA of the `normal_neighbours` nearest points within
  /// `normal_radius_m`; a point whose neighbourhood is not line-like gets none.
  /// They are computed on first use (a loop submap's scan touches a small part
  /// of it): the same values as computing them all up front, thread-safe.
  explicit MatchTarget(Points2 points, double normal_radius_m = 0.5, int normal_neighbours = 8);
  /// With normals already known (one per point, zero = none), e.g. carried by a
  /// local map; entries that are NaN are computed here, up front, as in the
  /// other constructor.
  MatchTarget(Points2 points, std::vector<Eigen::Vector2d> normals, double normal_radius_m = 0.5,
              int normal_neighbours = 8);
  ~MatchTarget();
  MatchTarget(const MatchTarget&) = delete;
  MatchTarget& operator=(const MatchTarget&) = delete;

  const Points2& points() const { return points_; }
  std::size_t size() const { return points_.size(); }
  bool empty() const { return points_.empty(); }
  /// Unit normal of point i (zero vector when it has none).
  Eigen::Vector2d normal(std::size_t i) const {
    if (!lazy_ || lazy_[i].load(std::memory_order_acquire) == kReady) return normals_[i];
    return computeLazyNormal(i);
  }
  bool hasNormal(std::size_t i) const { return normal(i).squaredNorm() > 0.5; }
  /// How many normals have been computed so far (all of them for the
  /// constructor with normals).
  std::size_t normalsComputed() const;

  /// Nearest target point within max_distance_m.
  std::optional<Neighbour> nearest(const Eigen::Vector2d& q, double max_distance_m) const;
  /// The NDT grid of edge cell_m (built at the first request, then cached).
  const NdtGrid& ndtGrid(double cell_m) const;

 private:
  struct Tree;
  static constexpr std::uint8_t kReady = 2;
  Eigen::Vector2d pointNormal(std::size_t i) const;
  Eigen::Vector2d computeLazyNormal(std::size_t i) const;
  Points2 points_;
  double normal_radius_m_;
  int normal_neighbours_;
  mutable std::vector<Eigen::Vector2d> normals_;
  /// Per point 0 = not computed, 1 = being written, 2 = ready (lazy mode only).
  std::unique_ptr<std::atomic<std::uint8_t>[]> lazy_;
  std::unique_ptr<Tree> tree_;
  mutable std::mutex ndt_mutex_;
  mutable std::map<double, std::unique_ptr<NdtGrid>> ndt_grids_;
};

}  // namespace slamnav::odometry
