#include "slamnav/navigation/LocalizationMap.h"

#include "slamnav/common/Error.h"

namespace slamnav::navigation {

namespace {
constexpr int kFreeBelowPercent = 25;  // ROS map_server's free_thresh ~0.2-0.25
}

LocalizationMap::LocalizationMap(const planning::OccupancyGrid& grid, const LocalizerParams& params)
    : params_(params), geometry_(grid.geometry), free_(grid.geometry.cellCount(), 0) {
  odometry::Points2 points;
  free_min_ = Eigen::Vector2d::Constant(1e300), free_max_ = Eigen::Vector2d::Constant(-1e300);
  for (int cy = 0; cy < geometry_.height; ++cy)
    for (int cx = 0; cx < geometry_.width; ++cx) {
      const int v = grid.at(cx, cy);
      const Eigen::Vector2d c = geometry_.cellCenter({cx, cy});
      if (v >= params.occupied_threshold) points.push_back(c);
      if (v >= 0 && v < kFreeBelowPercent) {
        free_[geometry_.index(cx, cy)] = 1;
        free_min_ = free_min_.cwiseMin(c), free_max_ = free_max_.cwiseMax(c);
      }
    }
  if (points.size() < 20)
    throw common::InputError("localization map", common::InputError::kNoRecord,
                             std::to_string(points.size()) + " occupied cells (need at least 20 to match scans against)");
  target_ = std::make_unique<odometry::MatchTarget>(std::move(points));
}

bool LocalizationMap::isFree(const Eigen::Vector2d& p_map) const {
  const Eigen::Vector2i c = geometry_.worldToCell(p_map);
  return geometry_.inBounds(c) && free_[geometry_.index(c)] != 0;
}

const odometry::LikelihoodGrid& LocalizationMap::likelihood() const {
  if (!likelihood_)
    likelihood_ = std::make_unique<odometry::LikelihoodGrid>(target_->points(), params_.reloc_resolution_m,
                                                             params_.reloc_sigma_m, params_.reloc_tile_m,
                                                             params_.reloc_levels);
  return *likelihood_;
}

}  // namespace slamnav::navigation
