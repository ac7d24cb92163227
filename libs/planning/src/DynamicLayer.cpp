// Dynamic obstacle layer: ray-traced clearing, marking, decay, seed cost.
#include "slamnav/planning/DynamicLayer.h"

#include <algorithm>
#include <cmath>
#include <limits>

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
  for (std::size_t i : echoes) mark(i, scan.stamp_s);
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
  // Window: the marks' bounding box grown by the radius where the cost drops below cutoff.
  const double reach_m = std::max(p_.cost_length_m * std::log(p_.cost_gain / p_.cost_cutoff), base.inscribed_radius_m);
  const int pad = static_cast<int>(std::ceil(reach_m / geometry_.resolution_m)) + 1;
  int x0 = geometry_.width, y0 = geometry_.height, x1 = -1, y1 = -1;
  for (std::uint32_t i : marked_) {
    const int cx = static_cast<int>(i % geometry_.width), cy = static_cast<int>(i / geometry_.width);
    x0 = std::min(x0, cx), y0 = std::min(y0, cy), x1 = std::max(x1, cx), y1 = std::max(y1, cy);
  }
  x0 = std::max(0, x0 - pad), y0 = std::max(0, y0 - pad);
  x1 = std::min(geometry_.width - 1, x1 + pad), y1 = std::min(geometry_.height - 1, y1 + pad);
  const int w = x1 - x0 + 1, h = y1 - y0 + 1;
  std::vector<std::uint8_t> mask(static_cast<std::size_t>(w) * h, 0);
  for (std::uint32_t i : marked_)
    mask[(i / geometry_.width - y0) * w + (i % geometry_.width - x0)] = 1;
  const std::vector<float> d = distanceToMarked(mask, w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const double d_m = d[y * w + x] * geometry_.resolution_m;
      if (d_m > reach_m) continue;
      std::uint8_t& c = out.at(x0 + x, y0 + y);
      if (d_m <= 0) { c = cost::kLethal; continue; }
      if (c == cost::kLethal || c == cost::kInscribed) continue;
      if (d_m <= base.inscribed_radius_m) { c = cost::kInscribed; continue; }
      if (c == cost::kUnknown) continue;  // stays unknown: no echo says otherwise
      const double dyn = c + p_.cost_gain * std::exp(-d_m / p_.cost_length_m);
      c = static_cast<std::uint8_t>(std::lround(std::min(dyn, p_.cost_cap)));
    }
  }
  return out;
}

}  // namespace slamnav::planning
