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
#include <vector>

#include "slamnav/odometry/NdtGrid.h"
#include "slamnav/odometry/Scan.h"

namespace slamnav::odometry {

struct Neighbour {
  std::size_t index = 0;
  double distance2 = 0.0;  ///< squared distance, m^2
};

/// One source point's last nearest-neighbour search, kept so that a query from
/// a nearby position (the next Gauss-Newton iteration) can be answered without
/// searching: see MatchTarget::nearest(q, max_distance_m, memo). Only ever use
/// it with the target it was filled by.
struct NearestMemo {
  static constexpr int kCandidates = 2;
  enum class State : std::uint8_t { Empty, Position, Bounded };
  double qx = 0.0, qy = 0.0;  ///< where the last search ran
  double others_m = 0.0;      ///< Bounded: lower bound from there on every non-candidate's distance
  std::uint32_t candidates[kCandidates] = {};  ///< Bounded: the nearest points from there, nearest first
  std::uint8_t count = 0;                     ///< Bounded: how many
  State state = State::Empty;                 ///< Position: only where the last search ran
};

/// One memo per source point, for the target `target_id` (MatchTarget::id()).
struct NearestMemos {
  std::uint64_t target_id = 0;
  std::vector<NearestMemo> points;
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
  /// Unique per constructed target (never reused): what a NearestMemo is valid for.
  std::uint64_t id() const { return id_; }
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
  /// The same answer as nearest(q, max_distance_m), bit for bit, reusing this
  /// source point's last search (`memo`, from any earlier call with any bound)
  /// when it proves the answer: with the query moved by d since then, every
  /// point but the remembered candidates is at least (bound on the others - d)
  /// away, so the nearest candidate is the nearest point while it is closer
  /// than that (its distance is computed as the search would). Otherwise it
  /// searches: the first time plainly (remembering the position), then for
  /// the nearest kCandidates + 1 points within a slightly larger bound.
  std::optional<Neighbour> nearest(const Eigen::Vector2d& q, double max_distance_m, NearestMemo& memo) const;
  /// The NDT grid of edge cell_m (built at the first request, then cached).
  const NdtGrid& ndtGrid(double cell_m) const;

 private:
  struct Tree;
  static constexpr std::uint8_t kReady = 2;
  Eigen::Vector2d pointNormal(std::size_t i) const;
  Eigen::Vector2d computeLazyNormal(std::size_t i) const;
  Points2 points_;
  std::uint64_t id_;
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
