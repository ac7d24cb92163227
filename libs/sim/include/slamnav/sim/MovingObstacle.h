// Scripted dynamic obstacles: a pedestrian walking a waypoint path at a
// constant speed, or a door (rectangle) that appears at a given time.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "slamnav/config/Field.h"
#include "slamnav/sim/Shape2.h"

namespace slamnav::sim {

/// One [obstacle.<name>] section of a scenario.
struct MovingObstacleParams {
  std::string type = "pedestrian";
  double radius_m = 0.25;               ///< pedestrian body radius
  std::vector<double> waypoints;        ///< x0 y0 x1 y1 ... (m), pedestrian path
  double speed_mps = 1.0;               ///< pedestrian walking speed
  double start_s = 0.0;                 ///< pedestrian starts walking at this time
  std::string at_end = "bounce";        ///< after the last waypoint: bounce, loop or stop
  std::vector<double> rect;             ///< door: x0 y0 x1 y1 (m)
  double appear_s = 0.0;                ///< door: closed from this time on

  template <class V>
  void visit(V& v) {
    v.field("type", type, "pedestrian or door", config::Choices{{"pedestrian", "door"}});
    v.field("radius_m", radius_m, "pedestrian radius", config::positive());
    v.field("waypoints", waypoints, "pedestrian path: x0 y0 x1 y1 ... (m)");
    v.field("speed_mps", speed_mps, "pedestrian speed", config::nonNegative());
    v.field("start_s", start_s, "time the pedestrian starts walking", config::nonNegative());
    v.field("at_end", at_end, "after the last waypoint", config::Choices{{"bounce", "loop", "stop"}});
    v.field("rect", rect, "door rectangle: x0 y0 x1 y1 (m)");
    v.field("appear_s", appear_s, "time the door closes (appears)", config::nonNegative());
  }
  void validate() const;
};

class MovingObstacle {
 public:
  MovingObstacle(std::string name, const MovingObstacleParams& params);

  const std::string& name() const { return name_; }
  /// Doors are solid like walls once closed; pedestrians may walk into the robot.
  bool solid() const { return params_.type == "door"; }
  /// The obstacle's shape in the world at time t, or nothing when absent.
  std::optional<Shape2> shapeAt(double t_s) const;

 private:
  Eigen::Vector2d pedestrianPosition(double t_s) const;

  std::string name_;
  MovingObstacleParams params_;
  std::vector<Eigen::Vector2d> path_;
  std::vector<double> cumulative_m_;  ///< arc length at each waypoint
};

}  // namespace slamnav::sim
