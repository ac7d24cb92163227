// The navigator's state machine, free of middleware: values in (pose, speed,
// obstacle points, time), a velocity command and the phase out.
//   idle -> planning -> following <-> recovering -> arrived | failed(reason)
// A goal with a heading is finished by rotating in place once within its xy
// tolerance (latched until the robot drifts 0.15 m beyond it); a pose jump
// (relocalization) beyond replan_jump_m replans from the new pose.
// Planning runs A* on the static + dynamic costmap (the static one alone when
// live obstacles close every way), following runs DWA on a rolling window and
// checks the path against the live costmap (replanning when it is blocked),
// recovering backs up / rotates (alternately) when DWA has no legal rollout,
// oscillates or makes no progress; too many recoveries in a row is "stuck".
// While the pose is invalid (the localizer is lost) the navigator is
// relocalizing: it brakes, then spins in place (scan-checked, both ways) so
// the global relocalizer gets new views; a valid pose again replans from it,
// lost beyond lost_timeout_s fails as "localization lost".
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "slamnav/control/BackUpRecovery.h"
#include "slamnav/control/DwaController.h"
#include "slamnav/control/OscillationDetector.h"
#include "slamnav/control/ProgressChecker.h"
#include "slamnav/control/RotateRecovery.h"
#include "slamnav/navigation/NavigatorParams.h"
#include "slamnav/planning/AStarPlanner.h"
#include "slamnav/planning/DynamicLayer.h"
#include "slamnav/planning/Footprint.h"
#include "slamnav/planning/GridDistanceField.h"
#include "slamnav/planning/OccupancyGrid.h"

namespace slamnav::navigation {

enum class NavPhase { Idle, Planning, Following, Recovering, Relocalizing, Arrived, Failed };
enum class FailureReason { None, StartOccupied, GoalOccupied, NoPath, TimedOut, Stuck, LocalizationLost };
std::string toString(NavPhase p);
std::string toString(FailureReason r);

struct Goal {
  Eigen::Vector2d xy_map;
  double tolerance_m = 0.3;
  std::optional<double> yaw_rad;  ///< final heading (none: any); reached by rotating in place
  double yaw_tolerance_rad = 0.17;
};

struct NavInput {
  double stamp_s = 0;
  common::Pose2 T_map_base;
  control::Velocity2 velocity;                 ///< measured, base frame
  std::vector<Eigen::Vector2d> obstacles_base;  ///< sensed obstacle points now
  /// false: the localizer is lost; T_map_base is meaningless and velocity is
  /// the last command (the obstacles are still sensed in the base frame).
  bool pose_valid = true;
};

struct NavOutput {
  NavPhase phase = NavPhase::Idle;
  FailureReason reason = FailureReason::None;
  std::string detail;       ///< human words for a failure
  control::Velocity2 cmd;   ///< zero when idle, arrived or failed
};

struct NavStats {
  int plans = 0, blocked_replans = 0, recoveries = 0, cycles = 0;
  int lost_episodes = 0;      ///< entries into relocalizing
  double time_lost_s = 0;     ///< summed over the episodes (the last one until now)
};

class NavigatorCore {
 public:
  /// `footprint` is the robot's true outline (the controller checks it exactly).
  NavigatorCore(const NavigatorConfig& config, const planning::OccupancyGrid& prior_map,
                const planning::Footprint& footprint);

  /// New request: forget the old one, plan at the next step.
  void setGoals(std::vector<Goal> goals);
  NavOutput step(const NavInput& in);

  NavPhase phase() const { return phase_; }
  const NavStats& stats() const { return stats_; }
  const std::vector<Eigen::Vector2d>& path() const { return path_; }
  const planning::Costmap& staticCostmap() const { return static_; }

 private:
  NavOutput fail(FailureReason r, const std::string& detail);
  NavOutput plan(const NavInput& in, const planning::Costmap& live);
  NavOutput follow(const NavInput& in);
  bool turnCollides(const NavInput& in, double yaw_error_rad);
  NavOutput recover(const NavInput& in);
  NavOutput startRecovery(const NavInput& in, const std::string& why);
  NavOutput relocalizing(const NavInput& in);
  bool pathBlocked(const NavInput& in, planning::Costmap& live_out);
  NavOutput running(const control::Velocity2& cmd) const { return {phase_, FailureReason::None, "", cmd}; }
  planning::Costmap planningCostmapNow(double now_s);
  planning::PlanResult planWithFallbacks(const NavInput& in, const planning::Costmap& live, const planning::Costmap*& used);

  NavigatorConfig cfg_;
  planning::Footprint footprint_;
  planning::OccupancyGrid prior_;
  planning::Costmap static_;
  planning::DynamicLayer layer_;
  planning::AStarPlanner planner_;
  control::DwaController dwa_;
  control::OscillationDetector oscillation_;
  control::ProgressChecker progress_;
  control::RotateRecovery rotate_;
  control::BackUpRecovery backup_;

  NavPhase phase_ = NavPhase::Idle;
  FailureReason reason_ = FailureReason::None;
  std::string detail_;
  std::vector<Goal> goals_;
  std::size_t goal_index_ = 0;
  std::vector<Eigen::Vector2d> path_;
  planning::GridDistanceField goal_field_;  ///< travel distance to the current goal, rebuilt with every plan
  double request_start_s_ = -1, last_blocked_check_s_ = -1e9, last_plan_s_ = -1e9;
  int no_legal_cycles_ = 0, recoveries_in_row_ = 0;
  bool goal_latched_ = false;  ///< within the goal's xy tolerance: turning to its heading
  std::optional<common::Pose2> last_pose_;  ///< of the previous cycle (pose jumps trigger a replan)
  bool narrowed_ = false;  ///< static_ was rebuilt for the inscribed radius
  bool backing_up_ = false;  ///< which recovery is running
  common::Pose2 T_map_recovered_;
  common::Pose2 T_map_recovery_start_;  ///< where the running recovery started
  double recovery_start_s_ = 0;
  int stalled_in_row_ = 0;  ///< recoveries in a row that did not move the base
  double lost_since_s_ = 0, lost_yaw_rad_ = 0, lost_last_s_ = 0;  ///< relocalizing: start, integrated spin
  double lost_dir_ = 1;  ///< spin direction (+1 left)
  bool align_pending_ = false;  ///< a new path: turn to its heading first (align_to_path_deg)
  bool progress_started_align_ = false;  ///< turning to the path (until within 10 deg)
  NavStats stats_;
};

}  // namespace slamnav::navigation
