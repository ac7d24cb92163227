// Dynamic obstacle layer: ray-traced clearing, marking, decay, seed cost.
#include "slamnav/planning/DynamicLayer.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "slamnav/planning/CostmapWindow.h"
#include "slamnav/planning/DistanceTransform.h"
#include "slamnav/planning/RayTrace.h"

namespace slamnav::planning {

namespace {
constexpr double kNotMarked = std::numeric_limits<double>::quiet_NaN();
}

void DynamicLayerParams::validate() const {
  if (cost_cutoff >= cost_gain && cost_gain > 0)
    throw config::InvalidParam("cost_cutoff", "must be below cost_gain");
}

DynamicLayer::DynamicLayer(const Costmap& static_costmap, const DynamicLayerParams& p)
    : p_(p),
      geometry_(static_costmap.geometry),
      near_static_(geometry_.cellCount(), 0),
      stamp_(geometry_.cellCount(), kNotMarked),
      listed_(geometry_.cellCount(), 0) {
  std::vector<std::uint8_t> lethal(geometry_.cellCount(), 0);
  for (std::size_t i = 0; i < lethal.size(); ++i) lethal[i] = static_costmap.cells[i] == cost::kLethal;
  const std::vector<float> d = distanceToMarked(lethal, geometry_.width, geometry_.height);
  const double r_cells = p_.static_match_radius_m / geometry_.resolution_m;
  for (std::size_t i = 0; i < d.size(); ++i) near_static_[i] = d[i] <= r_cells ? 1 : 0;
}

void DynamicLayer::clearRay(const Eigen::Vector2i& from, const Eigen::Vector2i& to, bool include_end) {
  traceLine(from, to, include_end, [&](int cx, int cy) {
    if (geometry_.inBounds(cx, cy)) stamp_[geometry_.index(cx, cy)] = kNotMarked;
    return true;
  });
}

void DynamicLayer::mark(std::size_t index, double stamp_s) {
  stamp_[index] = stamp_s;
  if (!listed_[index]) {
    listed_[index] = 1;
    marked_.push_back(static_cast<std::uint32_t>(index));
  }
}

void DynamicLayer::addScan(const LaserScan2& scan) {
  const Eigen::Vector2i origin = geometry_.worldToCell(scan.T_map_laser.translation());
  std::vector<std::size_t> echoes;
  for (std::size_t k = 0; k < scan.ranges_m.size(); ++k) {
    const double r = scan.ranges_m[k];
    if (std::isfinite(r) && r < scan.range_min_m) continue;  // invalid, tells nothing
    const bool echo = std::isfinite(r) && r < scan.range_max_m;
    const double bearing = scan.angle_min_rad + k * scan.angle_increment_rad;
    const Eigen::Vector2d dir(std::cos(bearing), std::sin(bearing));
    const double clear_r = echo ? std::min(r, p_.clear_max_range_m) : p_.clear_max_range_m;
    const Eigen::Vector2i end = geometry_.worldToCell(scan.T_map_laser * (clear_r * dir));
    // An echo's own cell is not cleared; a truncated or no-echo ray clears its last cell too.
    clearRay(origin, end, !echo || r > p_.clear_max_range_m);
    if (!echo || r > p_.mark_max_range_m) continue;
    const Eigen::Vector2i hit = geometry_.worldToCell(scan.T_map_laser * (r * dir));
    if (geometry_.inBounds(hit) && !near_static_[geometry_.index(hit)]) echoes.push_back(geometry_.index(hit));
  }
  clearSeenThrough(scan);
  for (std::size_t i : echoes) mark(i, scan.stamp_s);
}

// Ray tracing misses marks lying between two beams (beams diverge: at 3 m and
// 1 deg they are a cell apart). So also project every mark into the scan and
// clear it when the beams around its bearing all reach beyond it.
void DynamicLayer::clearSeenThrough(const LaserScan2& scan) {
  if (scan.ranges_m.empty() || scan.angle_increment_rad == 0) return;
  const common::Pose2 T_laser_map = scan.T_map_laser.inverse();
  const double tolerance_m = geometry_.resolution_m * std::sqrt(2.0);
  const int n = static_cast<int>(scan.ranges_m.size());
  const auto reach = [&](int k) {  // how far beam k saw free space
    const double r = scan.ranges_m[k];
    if (!std::isfinite(r) || r >= scan.range_max_m) return std::isnan(r) ? 0.0 : p_.clear_max_range_m;
    return r < scan.range_min_m ? 0.0 : std::min(r, p_.clear_max_range_m);
  };
  for (std::uint32_t i : marked_) {
    if (std::isnan(stamp_[i])) continue;
    const Eigen::Vector2d q = T_laser_map * geometry_.cellCenter({static_cast<int>(i % geometry_.width),
                                                                  static_cast<int>(i / geometry_.width)});
    const double r = q.norm();
    const int k = static_cast<int>(std::lround((std::atan2(q.y(), q.x()) - scan.angle_min_rad) / scan.angle_increment_rad));
    if (k < 0 || k >= n || r > p_.clear_max_range_m) continue;  // outside the field of view
    bool seen_through = true;
    for (int j = std::max(0, k - 1); j <= std::min(n - 1, k + 1) && seen_through; ++j)
      seen_through = reach(j) > r + tolerance_m;
    if (seen_through) stamp_[i] = kNotMarked;
  }
}

void DynamicLayer::decay(double now_s) {
  std::size_t kept = 0;
  for (std::uint32_t i : marked_) {
    const double s = stamp_[i];
    if (!std::isnan(s) && now_s - s <= p_.decay_time_s) {
      marked_[kept++] = i;
    } else {
      stamp_[i] = kNotMarked;
      listed_[i] = 0;
    }
  }
  marked_.resize(kept);
}

std::size_t DynamicLayer::markCount() const {
  return std::count_if(marked_.begin(), marked_.end(), [&](std::uint32_t i) { return !std::isnan(stamp_[i]); });
}

bool DynamicLayer::isMarked(int cx, int cy) const {
  return geometry_.inBounds(cx, cy) && !std::isnan(stamp_[geometry_.index(cx, cy)]);
}

Costmap DynamicLayer::apply(const Costmap& base, double now_s) {
  decay(now_s);
  Costmap out = base;
  if (marked_.empty()) return out;
  const Eigen::Vector2i off = windowOffset(geometry_, base.geometry);  // base's origin in layer cells
  // Work area: the marks' bounding box grown by the radius where the cost drops
  // below cutoff, clipped to base. Marks outside base still count.
  const double reach_m = std::max(p_.cost_length_m * std::log(p_.cost_gain / p_.cost_cutoff), base.inscribed_radius_m);
  const int pad = static_cast<int>(std::ceil(reach_m / geometry_.resolution_m)) + 1;
  int x0 = geometry_.width, y0 = geometry_.height, x1 = -1, y1 = -1;
  for (std::uint32_t i : marked_) {
    const int cx = static_cast<int>(i % geometry_.width), cy = static_cast<int>(i / geometry_.width);
    x0 = std::min(x0, cx), y0 = std::min(y0, cy), x1 = std::max(x1, cx), y1 = std::max(y1, cy);
  }
  x0 = std::max(off.x(), x0 - pad), y0 = std::max(off.y(), y0 - pad);
  x1 = std::min(off.x() + base.geometry.width - 1, x1 + pad), y1 = std::min(off.y() + base.geometry.height - 1, y1 + pad);
  if (x1 < x0 || y1 < y0) return out;
  // The transform runs on the work area plus the pad, so marks just outside it count.
  const int ex0 = std::max(0, x0 - pad), ey0 = std::max(0, y0 - pad);
  const int w = std::min(geometry_.width - 1, x1 + pad) - ex0 + 1, h = std::min(geometry_.height - 1, y1 + pad) - ey0 + 1;
  std::vector<std::uint8_t> mask(static_cast<std::size_t>(w) * h, 0);
  for (std::uint32_t i : marked_) {
    const int mx = static_cast<int>(i % geometry_.width) - ex0, my = static_cast<int>(i / geometry_.width) - ey0;
    if (mx >= 0 && my >= 0 && mx < w && my < h) mask[my * w + mx] = 1;
  }
  const std::vector<float> d = distanceToMarked(mask, w, h);
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      const double d_m = d[(y - ey0) * w + (x - ex0)] * geometry_.resolution_m;
      if (d_m <= reach_m) addDynamicCost(out.at(x - off.x(), y - off.y()), d_m, base.inscribed_radius_m);
    }
  return out;
}

void DynamicLayer::addDynamicCost(std::uint8_t& c, double d_m, double inscribed_m) const {
  if (d_m <= 0) { c = cost::kLethal; return; }
  if (c == cost::kLethal || c == cost::kInscribed) return;
  if (d_m <= inscribed_m + 1e-6) { c = cost::kInscribed; return; }
  if (c == cost::kUnknown) return;  // stays unknown: no echo says otherwise
  const double dyn = c + p_.cost_gain * std::exp(-d_m / p_.cost_length_m);
  c = static_cast<std::uint8_t>(std::lround(std::min(dyn, p_.cost_cap)));
}

}  // namespace slamnav::planning
