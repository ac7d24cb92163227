#include "slamnav/sim/Simulator.h"

#include <mrpt/obs/CObservation2DRangeScan.h>

#include <algorithm>

namespace slamnav::sim {

void RobotParams::validate() const {
  if (!footprint.empty() && (footprint.size() < 6 || footprint.size() % 2 != 0))
    throw config::InvalidParam("footprint", "needs at least 3 x y pairs");
}

Shape2 RobotParams::shape() const {
  if (footprint.empty()) return Shape2::circle({0, 0}, radius_m);
  std::vector<Eigen::Vector2d> v;
  for (size_t i = 0; i + 1 < footprint.size(); i += 2) v.emplace_back(footprint[i], footprint[i + 1]);
  return Shape2::polygon(std::move(v));
}

Simulator::Simulator(WorldMap world, const RobotParams& robot, const OdometryNoiseParams& odometry,
                     const LidarParams& lidar, std::vector<MovingObstacle> obstacles, const common::Pose2& T_world_base0)
    : world_(std::move(world)),
      footprint_(robot.shape()),
      robot_(robot.limits, odometry, T_world_base0),
      lidar_(lidar),
      obstacles_(std::move(obstacles)) {}

void Simulator::step(double dt_s) {
  const double depth_before = solidPenetration(robot_.T_world_base());
  const auto blocked = [&](const DiffDriveRobot& r) {
    const double depth = solidPenetration(r.T_world_base());
    return depth > 0 && depth >= depth_before - 1e-9;
  };
  const DiffDriveRobot before = robot_;
  robot_.step(dt_s);
  bumped_ = blocked(robot_);
  if (bumped_) {
    // Move up to the contact (bisection on the fraction of the step), then halt.
    robot_ = before;
    double lo = 0, hi = 1;
    for (int i = 0; i < 8; ++i) {
      const double mid = 0.5 * (lo + hi);
      DiffDriveRobot trial = before;
      trial.step(mid * dt_s);
      if (blocked(trial)) {
        hi = mid;
      } else {
        lo = mid;
        robot_ = trial;
      }
    }
    robot_.halt();
    ++bumps_;
  }
  time_s_ += dt_s;
}

double Simulator::solidPenetration(const common::Pose2& T) const {
  const Shape2 body = footprint_.transformed(T.x, T.y, T.yaw);
  const double half_cell = 0.5 * world_.resolution();
  double depth = 0;
  for (const auto& p : world_.occupiedNear(body.center(), body.boundingRadius() + world_.resolution()))
    depth = std::max(depth, half_cell - body.signedDistance(p));
  for (const auto& o : obstacles_)
    if (o.solid())
      if (const auto shape = o.shapeAt(time_s_)) depth = std::max(depth, -body.distanceTo(*shape));
  return depth;
}

std::vector<Shape2> Simulator::obstacleShapesNow() const {
  std::vector<Shape2> out;
  for (const auto& o : obstacles_)
    if (auto s = o.shapeAt(time_s_)) out.push_back(*s);
  return out;
}

std::shared_ptr<mrpt::obs::CObservation2DRangeScan> Simulator::scan() {
  if (scan_ && scan_time_s_ == time_s_) return scan_;
  scan_ = lidar_.scan(world_, robot_.T_world_base(), obstacleShapesNow(), stamp());
  scan_time_s_ = time_s_;
  return scan_;
}

Clearance Simulator::clearance() const {
  const auto& T = robot_.T_world_base();
  const Shape2 body = footprint_.transformed(T.x, T.y, T.yaw);
  Clearance c;
  c.static_m = c.dynamic_m = kClearanceSearchM;
  // Occupied cells count as discs of half a cell around their centres.
  const double half_cell = 0.5 * world_.resolution();
  for (const auto& p : world_.occupiedNear(body.center(), body.boundingRadius() + kClearanceSearchM))
    c.static_m = std::min(c.static_m, body.signedDistance(p) - half_cell);
  // A blocked step touched the nearest solid thing (map or closed door).
  double nearest_solid_m = c.static_m;
  std::string nearest_solid = "map";
  for (const auto& o : obstacles_) {
    const auto s = o.shapeAt(time_s_);
    if (!s) continue;
    const double d = body.distanceTo(*s);
    c.dynamic_m = std::min(c.dynamic_m, d);
    if (o.solid() && d < nearest_solid_m) nearest_solid_m = d, nearest_solid = o.name();
    if (d <= 0 && c.touching.empty()) c.touching = o.name();
  }
  if (c.static_m <= 0) c.touching = "map";
  if (bumped_ && c.touching.empty()) c.touching = nearest_solid;
  c.in_collision = !c.touching.empty();
  return c;
}

}  // namespace slamnav::sim
