// The 2D navigation simulator: a differential-drive robot with a footprint in
// a static grid world with scripted moving obstacles, a lidar, and collision
// and clearance bookkeeping. Time is simulated: step(dt) advances everything.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "slamnav/sim/DiffDriveRobot.h"
#include "slamnav/sim/Lidar.h"
#include "slamnav/sim/MovingObstacle.h"
#include "slamnav/sim/Shape2.h"
#include "slamnav/sim/WorldMap.h"

namespace slamnav::sim {

/// The [robot] section: footprint and motion limits.
struct RobotParams {
  double radius_m = 0.25;         ///< circular footprint (used when footprint is empty)
  std::vector<double> footprint;  ///< polygon x0 y0 x1 y1 ... in the base frame (m)
  DiffDriveLimits limits;

  template <class V>
  void visit(V& v) {
    v.field("radius_m", radius_m, "radius of a circular footprint", config::positive());
    v.field("footprint", footprint, "polygon footprint x0 y0 x1 y1 ... (m, base frame); empty = circle");
    limits.visit(v);
  }
  void validate() const;
  /// The footprint in the base frame.
  Shape2 shape() const;
};

/// How close the robot is to everything at one instant.
struct Clearance {
  double static_m = 0;     ///< footprint to the nearest occupied cell (capped at the search radius)
  double dynamic_m = 0;    ///< footprint to the nearest moving obstacle (capped likewise)
  bool in_collision = false;  ///< overlapping, or the last step was blocked by the map
  std::string touching;    ///< "map" or the obstacle's name when in collision
  double min() const { return std::min(static_m, dynamic_m); }
};

class Simulator {
 public:
  static constexpr double kClearanceSearchM = 2.0;
  /// Simulated time 0 is this instant of mrpt::Clock (seconds since 1970).
  static constexpr double kEpochS = 1.7e9;

  Simulator(WorldMap world, const RobotParams& robot, const OdometryNoiseParams& odometry, const LidarParams& lidar,
            std::vector<MovingObstacle> obstacles, const common::Pose2& T_world_base0);

  /// Body velocity command, applied from the next step on (clamped to the limits).
  void command(double v_mps, double w_radps) { robot_.command(v_mps, w_radps); }
  /// Advance by dt. The map and closed doors are solid: a step that would push
  /// the footprint deeper into them is undone and the robot halts (a bump);
  /// pedestrians can overlap the robot (counted as collisions, not blocked).
  void step(double dt_s);
  /// Kidnap the robot: move it to T_world_base, the odometry does not see it.
  void teleport(const common::Pose2& T_world_base) {
    robot_.teleport(T_world_base);
    scan_time_s_ = -1;
  }
  /// Number of steps blocked by the static map so far.
  int bumps() const { return bumps_; }

  double time() const { return time_s_; }
  /// The current time as an mrpt::Clock stamp in seconds (kEpochS + time()).
  double stamp() const { return kEpochS + time_s_; }
  const DiffDriveRobot& robot() const { return robot_; }
  const WorldMap& world() const { return world_; }
  const Shape2& footprint() const { return footprint_; }
  const std::vector<MovingObstacle>& obstacles() const { return obstacles_; }
  /// Shapes of the obstacles present now.
  std::vector<Shape2> obstacleShapesNow() const;
  /// The scan at the current time (computed once per time step).
  std::shared_ptr<mrpt::obs::CObservation2DRangeScan> scan();
  Clearance clearance() const;

 private:
  WorldMap world_;
  Shape2 footprint_;
  DiffDriveRobot robot_;
  Lidar lidar_;
  std::vector<MovingObstacle> obstacles_;
  /// > 0: how deep the footprint at T_world_base is in the map or a closed door.
  double solidPenetration(const common::Pose2& T_world_base) const;

  double time_s_ = 0;
  int bumps_ = 0;
  bool bumped_ = false;  ///< the last step was blocked by the map
  double scan_time_s_ = -1;
  std::shared_ptr<mrpt::obs::CObservation2DRangeScan> scan_;
};

}  // namespace slamnav::sim
