#include "slamnav/sim/MovingObstacle.h"

#include <cmath>

namespace slamnav::sim {

void MovingObstacleParams::validate() const {
  if (type == "pedestrian") {
    if (waypoints.size() < 2 || waypoints.size() % 2 != 0)
      throw config::InvalidParam("waypoints", "a pedestrian needs x y pairs (at least one point)");
    if (!rect.empty()) throw config::InvalidParam("rect", "only doors have a rectangle");
  } else {
    if (rect.size() != 4) throw config::InvalidParam("rect", "a door needs exactly x0 y0 x1 y1");
    if (rect[2] <= rect[0] || rect[3] <= rect[1]) throw config::InvalidParam("rect", "needs x0 < x1 and y0 < y1");
    if (!waypoints.empty()) throw config::InvalidParam("waypoints", "doors do not walk");
  }
}

MovingObstacle::MovingObstacle(std::string name, const MovingObstacleParams& params)
    : name_(std::move(name)), params_(params) {
  for (size_t i = 0; i + 1 < params.waypoints.size(); i += 2) path_.emplace_back(params.waypoints[i], params.waypoints[i + 1]);
  if (params.at_end == "loop" && path_.size() > 1) path_.push_back(path_.front());  // walk back to the start
  double s = 0;
  for (size_t i = 0; i < path_.size(); ++i) {
    if (i > 0) s += (path_[i] - path_[i - 1]).norm();
    cumulative_m_.push_back(s);
  }
}

std::optional<Shape2> MovingObstacle::shapeAt(double t_s) const {
  if (params_.type == "door") {
    if (t_s < params_.appear_s) return std::nullopt;
    const auto& r = params_.rect;
    return Shape2::rectangle(r[0], r[1], r[2], r[3]);
  }
  return Shape2::circle(pedestrianPosition(t_s), params_.radius_m);
}

Eigen::Vector2d MovingObstacle::pedestrianPosition(double t_s) const {
  const double total = cumulative_m_.back();
  if (path_.size() == 1 || total <= 0) return path_.front();  // a standing pedestrian
  double s = std::max(0.0, t_s - params_.start_s) * params_.speed_mps;
  if (params_.at_end == "stop") {
    s = std::min(s, total);
  } else if (params_.at_end == "loop") {
    s = std::fmod(s, total);
  } else {  // bounce: walk back along the same path
    s = std::fmod(s, 2 * total);
    if (s > total) s = 2 * total - s;
  }
  if (path_.size() == 1) return path_.front();
  size_t i = 1;
  while (i + 1 < path_.size() && cumulative_m_[i] < s) ++i;
  const double seg = cumulative_m_[i] - cumulative_m_[i - 1];
  const double a = seg > 0 ? (s - cumulative_m_[i - 1]) / seg : 0.0;
  return path_[i - 1] + std::clamp(a, 0.0, 1.0) * (path_[i] - path_[i - 1]);
}

}  // namespace slamnav::sim
