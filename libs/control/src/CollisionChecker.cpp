// Costmap + raw-scan contact test for one footprint pose.
#include "slamnav/control/CollisionChecker.h"

#include "slamnav/planning/InflationLayer.h"
#include "slamnav/planning/SegmentTraversal.h"

#include <algorithm>
#include <cmath>

namespace slamnav::control {

namespace cost = planning::cost;

namespace {
// Lowest centre cost at which some footprint point may be on a lethal cell: the
// inflation cost at the circumscribed radius plus one cell diagonal (centre-sampled
// distances), computed for *this* footprint from the costmap's inflation settings.
// 255 = never (the inscribed zone already covers the polygon); 0 = always check.
std::uint8_t polygonCheckCost(const planning::Costmap& cm, const planning::Footprint& fp) {
  const double need_m = fp.circumscribedRadius() + std::sqrt(2.0) * cm.geometry.resolution_m;
  if (need_m <= cm.inscribed_radius_m) return 255;
  if (cm.cost_scaling_per_m <= 0) return 0;
  planning::InflationParams p;
  p.inflation_radius_m = cm.inflation_radius_m, p.cost_scaling_per_m = cm.cost_scaling_per_m;
  return planning::inflationCost(need_m, cm.inscribed_radius_m, p);
}
}  // namespace

CollisionChecker::CollisionChecker(const planning::Costmap& costmap, const planning::Footprint& footprint,
                                   const common::Pose2& T_map_base_now,
                                   const std::vector<Eigen::Vector2d>& scan_points_base, double scan_margin_m,
                                   bool exact_footprint)
    : costmap_(costmap),
      footprint_(footprint),
      T_base_map_now_(T_map_base_now.inverse()),
      margin_m_(scan_margin_m),
      reach_m_(footprint.circumscribedRadius() + scan_margin_m),
      exact_(exact_footprint),
      polygon_check_cost_(polygonCheckCost(costmap, footprint)) {
  if (scan_points_base.empty()) return;
  Eigen::Vector2d lo = scan_points_base.front(), hi = lo;
  for (const auto& p : scan_points_base) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  bucket_origin_ = lo;
  bucket_w_ = static_cast<int>((hi.x() - lo.x()) / reach_m_) + 1;
  bucket_h_ = static_cast<int>((hi.y() - lo.y()) / reach_m_) + 1;
  buckets_.resize(static_cast<std::size_t>(bucket_w_) * bucket_h_);
  for (const auto& p : scan_points_base) {
    const int bx = static_cast<int>((p.x() - lo.x()) / reach_m_), by = static_cast<int>((p.y() - lo.y()) / reach_m_);
    buckets_[by * bucket_w_ + bx].push_back(p);
  }
}

// Every cell whose centre is under the footprint (grown by half a cell), and the
// cells the polygon's edges cross: none may be lethal (off the map is contact).
bool CollisionChecker::lethalUnderFootprint(const common::Pose2& T) const {
  const auto& g = costmap_.geometry;
  const double r = footprint_.circumscribedRadius(), half = 0.5 * g.resolution_m;
  const Eigen::Vector2i lo = g.worldToCell(T.translation() - Eigen::Vector2d::Constant(r + half));
  const Eigen::Vector2i hi = g.worldToCell(T.translation() + Eigen::Vector2d::Constant(r + half));
  const common::Pose2 T_inv = T.inverse();
  for (int cy = lo.y(); cy <= hi.y(); ++cy)
    for (int cx = lo.x(); cx <= hi.x(); ++cx) {
      const Eigen::Vector2i c(cx, cy);
      const Eigen::Vector2d p_base = T_inv * g.cellCenter(c);
      if (!footprint_.contains(p_base, half)) continue;
      if (!g.inBounds(c) || costmap_.cells[g.index(c)] == cost::kLethal) return true;
    }
  return false;
}

bool CollisionChecker::costmapCollides(const common::Pose2& T) const {
  const std::uint8_t c = costmap_.costAt(T.translation());
  if (exact_) return c == cost::kLethal || lethalUnderFootprint(T);
  if (c == cost::kLethal || c == cost::kInscribed) return true;
  if (footprint_.isCircle()) return false;
  // Cheap centres are safe unless the polygon could reach past the map border (off-map = contact).
  const auto& geo = costmap_.geometry;
  const double border_m = std::min({T.x - geo.origin_x_m, geo.origin_x_m + geo.width * geo.resolution_m - T.x,
                                    T.y - geo.origin_y_m, geo.origin_y_m + geo.height * geo.resolution_m - T.y});
  if (polygon_check_cost_ > 0 && c < polygon_check_cost_ && border_m > footprint_.circumscribedRadius()) return false;
  // Polygon near obstacles: no cell its edges cross may be lethal (exact traversal).
  const auto& v = footprint_.vertices();
  const auto& g = costmap_.geometry;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const bool clear = planning::traverseSegment(g, T * v[i], T * v[(i + 1) % v.size()], [&](const Eigen::Vector2i& c, double) {
      return g.inBounds(c) && costmap_.cells[g.index(c)] != cost::kLethal;
    });
    if (!clear) return true;
  }
  return false;
}

bool CollisionChecker::scanCollides(const common::Pose2& T_map_base) const {
  if (buckets_.empty()) return false;
  const common::Pose2 T_now_pose = T_base_map_now_ * T_map_base;  // candidate pose in the scan's frame
  const common::Pose2 T_pose_now = T_now_pose.inverse();
  const Eigen::Vector2d c = T_now_pose.translation();
  const int bx0 = static_cast<int>(std::floor((c.x() - reach_m_ - bucket_origin_.x()) / reach_m_));
  const int by0 = static_cast<int>(std::floor((c.y() - reach_m_ - bucket_origin_.y()) / reach_m_));
  const double r2 = reach_m_ * reach_m_;
  for (int by = std::max(0, by0); by <= std::min(bucket_h_ - 1, by0 + 2); ++by)
    for (int bx = std::max(0, bx0); bx <= std::min(bucket_w_ - 1, bx0 + 2); ++bx)
      for (const auto& p : buckets_[by * bucket_w_ + bx])
        if ((p - c).squaredNorm() <= r2 && footprint_.contains(T_pose_now * p, margin_m_)) return true;
  return false;
}

bool CollisionChecker::collides(const common::Pose2& T_map_base) const {
  return costmapCollides(T_map_base) || scanCollides(T_map_base);
}

int CollisionChecker::firstCollision(const Trajectory& t) const {
  for (std::size_t k = 0; k < t.poses.size(); ++k)
    if (collides(t.poses[k])) return static_cast<int>(k);
  return -1;
}

}  // namespace slamnav::control
