#include "slamnav/slam/SubmapCache.h"

#include <algorithm>
#include <cmath>

#include "slamnav/odometry/CorrelativeMatcher.h"
#include "slamnav/odometry/LikelihoodGrid.h"
#include "slamnav/slam/LoopClosure.h"

namespace slamnav::slam {

using common::Pose2;

namespace {
constexpr double kMaxShiftM = 0.01, kMaxTurnRad = 0.2 * M_PI / 180.0;

bool same(const std::vector<Pose2>& a, const std::vector<Pose2>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const Pose2 d = a[i].inverse() * b[i];
    if (std::hypot(d.x, d.y) > kMaxShiftM || std::abs(d.yaw) > kMaxTurnRad) return false;
  }
  return true;
}
}  // namespace

const odometry::LikelihoodGrid& Submap::gridFor(const odometry::CorrelativeMatcher& wide) {
  if (!grid) grid = std::make_shared<const odometry::LikelihoodGrid>(wide.gridFor(target->points()));
  return *grid;
}

SubmapCache::SubmapCache(std::size_t half_width, double voxel_m, double normal_radius_m, std::size_t capacity)
    : half_width_(half_width), voxel_m_(voxel_m), normal_radius_m_(normal_radius_m), capacity_(capacity) {}

std::vector<Pose2> SubmapCache::relativePoses(const std::vector<Pose2>& T_map_kf, std::size_t center,
                                              std::size_t count) const {
  const auto [lo, hi] = submapWindow(center, half_width_, count);
  std::vector<Pose2> rel;
  const Pose2 inv = T_map_kf[center].inverse();
  for (std::size_t j = lo; j <= hi; ++j) rel.push_back(inv * T_map_kf[j]);
  return rel;
}

std::shared_ptr<Submap> SubmapCache::get(const std::vector<odometry::Points2>& points,
                                                              const std::vector<Pose2>& T_map_kf,
                                                              std::size_t center) {
  ++clock_;
  std::vector<Pose2> rel = relativePoses(T_map_kf, center, points.size());
  auto it = entries_.find(center);
  if (it != entries_.end() && same(it->second.T_center_kf, rel)) {
    it->second.last_use = clock_;
    return it->second.submap;
  }
  if (entries_.size() >= capacity_ && it == entries_.end()) {
    const auto oldest = std::min_element(entries_.begin(), entries_.end(), [](const auto& a, const auto& b) {
      return a.second.last_use < b.second.last_use;
    });
    entries_.erase(oldest);
  }
  ++builds_;
  auto submap = std::make_shared<Submap>();
  submap->target = std::make_shared<const odometry::MatchTarget>(
      buildSubmap(points, T_map_kf, center, half_width_, voxel_m_), normal_radius_m_);
  entries_[center] = {std::move(rel), submap, clock_};
  return submap;
}

}  // namespace slamnav::slam
