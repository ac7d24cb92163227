// Bounded local map in the odom frame: the most recent inserted scans within a
// radius of the robot, merged and voxel-decimated (oldest points kept, which
// anchors the map as in KISS-ICP), with its MatchTarget rebuilt on insertion.
// A point's normal is computed once, in the first merged map it joins, then kept.
#pragma once

#include <cstdint>
#include <deque>
#include <memory>

#include "slamnav/odometry/MatchTarget.h"

namespace slamnav::odometry {

struct LocalMapLimits {
  int max_scans = 20;
  double radius_m = 25.0;
  double voxel_m = 0.05;
  double normal_radius_m = 0.5;
};

class LocalMap {
 public:
  explicit LocalMap(const LocalMapLimits& limits) : limits_(limits) {}

  /// Add a scan (points in the base frame, robot at T_odom_base) and rebuild the target.
  void insert(const Points2& points_base, const common::Pose2& T_odom_base);
  bool empty() const { return scans_.empty(); }
  std::size_t scanCount() const { return scans_.size(); }
  /// Merged points in the odom frame, as matched against (nullptr when empty).
  const MatchTarget* target() const { return target_.get(); }

 private:
  struct Scan {
    common::Pose2 T_odom_base;
    Points2 points_odom;
    std::vector<Eigen::Vector2d> normals_odom;
  };
  std::shared_ptr<const MatchTarget> merge(const Eigen::Vector2d& centre);

  LocalMapLimits limits_;
  std::deque<Scan> scans_;
  /// Voxel keys seen by the current merge: open addressing, kept between
  /// merges; a slot is taken when its generation is the current merge's.
  std::vector<std::uint64_t> seen_key_;
  std::vector<std::uint32_t> seen_gen_;
  std::uint32_t generation_ = 0;
  std::shared_ptr<const MatchTarget> target_;
};

}  // namespace slamnav::odometry
