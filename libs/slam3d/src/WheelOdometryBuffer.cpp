#include "slamnav/slam3d/WheelOdometryBuffer.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace slamnav::slam3d {

std::optional<std::string> WheelOdometryBuffer::add(double stamp_s, const common::Pose2& p) {
  if (!std::isfinite(stamp_s) || !std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.yaw)) {
    ++dropped_;
    return std::string("wheel odometry reading with a non-finite value dropped");
  }
  if (!readings_.empty() && stamp_s <= readings_.back().stamp_s) {
    ++dropped_;
    std::ostringstream o;
    o << "wheel odometry reading at " << std::fixed << stamp_s << " s not after the previous one dropped";
    return o.str();
  }
  readings_.push_back({stamp_s, p});
  return std::nullopt;
}

std::optional<common::Pose2> WheelOdometryBuffer::at(double t) const {
  if (readings_.empty() || t < readings_.front().stamp_s || t > readings_.back().stamp_s) return std::nullopt;
  const auto it = std::lower_bound(readings_.begin(), readings_.end(), t,
                                   [](const Reading& r, double s) { return r.stamp_s < s; });
  if (it->stamp_s == t) return it->pose;
  const Reading& b = *it;
  const Reading& a = *(it - 1);
  if (b.stamp_s - a.stamp_s > max_gap_s_) return std::nullopt;
  return common::interpolate(a.pose, b.pose, (t - a.stamp_s) / (b.stamp_s - a.stamp_s));
}

std::optional<common::Pose2> WheelOdometryBuffer::increment(double t0, double t1) const {
  const auto a = at(t0), b = at(t1);
  if (!a || !b) return std::nullopt;
  // No gap between them either.
  const auto lo = std::lower_bound(readings_.begin(), readings_.end(), std::min(t0, t1),
                                   [](const Reading& r, double s) { return r.stamp_s < s; });
  for (auto it = lo; it != readings_.end() && it->stamp_s <= std::max(t0, t1); ++it)
    if (it != readings_.begin() && it->stamp_s - (it - 1)->stamp_s > max_gap_s_) return std::nullopt;
  return common::between(*a, *b);
}

void WheelOdometryBuffer::dropBefore(double t) {
  while (readings_.size() > 2 && readings_[1].stamp_s < t) readings_.pop_front();
}

}  // namespace slamnav::slam3d
