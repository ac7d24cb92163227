#include "slamnav/odometry/LocalMap.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "slamnav/odometry/FastFloor.h"

namespace slamnav::odometry {

void LocalMap::insert(const Points2& points_base, const common::Pose2& T_odom_base) {
  Scan s{T_odom_base, {}, {}};
  s.points_odom.reserve(points_base.size());
  const Eigen::Matrix2d R = T_odom_base.rotation();
  const Eigen::Vector2d t = T_odom_base.translation();
  for (const auto& p : points_base) s.points_odom.push_back(R * p + t);
  s.normals_odom.assign(points_base.size(), Eigen::Vector2d::Constant(std::nan("")));  // computed in the merged map
  scans_.push_back(std::move(s));
  while (static_cast<int>(scans_.size()) > limits_.max_scans) scans_.pop_front();
  target_ = merge(T_odom_base.translation());
}

std::shared_ptr<const MatchTarget> LocalMap::merge(const Eigen::Vector2d& centre) {
  // One point per voxel, the oldest first: older points anchor the map.
  std::size_t total = 0;
  for (const auto& sc : scans_) total += sc.points_odom.size();
  // Power-of-two table at most half full: linear probing stays short.
  std::size_t slots = 16;
  while (slots < 2 * total) slots <<= 1;
  if (seen_key_.size() < slots || ++generation_ == 0) {
    seen_key_.assign(std::max(slots, seen_key_.size()), 0);
    seen_gen_.assign(seen_key_.size(), 0);
    generation_ = 1;
  }
  const std::size_t mask = seen_key_.size() - 1;
  // True when `key` was not in the table yet (and inserts it).
  auto insert = [&](std::uint64_t key) {
    std::size_t h = std::size_t((key * 0x9E3779B97F4A7C15ull) >> 20) & mask;
    for (;; h = (h + 1) & mask) {
      if (seen_gen_[h] != generation_) {
        seen_gen_[h] = generation_, seen_key_[h] = key;
        return true;
      }
      if (seen_key_[h] == key) return false;
    }
  };
  Points2 pts;
  std::vector<Eigen::Vector2d> normals;
  std::vector<Eigen::Vector2d*> origin;  // where each merged point's normal is stored
  pts.reserve(total);
  normals.reserve(total);
  origin.reserve(total);
  const double inv = 1.0 / limits_.voxel_m;
  for (auto& sc : scans_) {
    if ((sc.T_odom_base.translation() - centre).norm() > limits_.radius_m) continue;
    for (std::size_t i = 0; i < sc.points_odom.size(); ++i) {
      const Eigen::Vector2d& p = sc.points_odom[i];
      if ((p - centre).squaredNorm() > limits_.radius_m * limits_.radius_m) continue;
      const std::int32_t ix = detail::floorToInt(p.x() * inv), iy = detail::floorToInt(p.y() * inv);
      if (!insert((std::uint64_t(std::uint32_t(ix)) << 32) | std::uint32_t(iy))) continue;
      pts.push_back(p);
      normals.push_back(sc.normals_odom[i]);
      origin.push_back(&sc.normals_odom[i]);
    }
  }
  // Normals are computed once, in the map a point first joins, and kept.
  auto target = std::make_shared<MatchTarget>(std::move(pts), std::move(normals), limits_.normal_radius_m);
  for (std::size_t i = 0; i < origin.size(); ++i) *origin[i] = target->normal(i);
  return target;
}

}  // namespace slamnav::odometry
