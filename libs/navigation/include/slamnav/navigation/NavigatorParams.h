// The navigator's own settings ([navigator]) and everything it reads from an
// INI: one section per component, loaded strictly by loadNavigatorConfig().
#pragma once

#include "slamnav/config/Field.h"
#include "slamnav/control/BackUpRecovery.h"
#include "slamnav/control/CriticParams.h"
#include "slamnav/control/DwaParams.h"
#include "slamnav/control/OscillationDetector.h"
#include "slamnav/control/ProgressChecker.h"
#include "slamnav/control/RotateRecovery.h"
#include "slamnav/navigation/LocalizerParams.h"
#include "slamnav/planning/AStarPlanner.h"
#include "slamnav/planning/DynamicLayer.h"
#include "slamnav/planning/InflationLayer.h"
#include "slamnav/planning/PathSmoother.h"

namespace slamnav::config {
class Loader;
}

namespace slamnav::navigation {

struct NavigatorParams {
  /// The costmap is inflated for the circumscribed radius + this, so paths the
  /// planner finds are paths the controller (scan margin, centre-sampled cells) accepts.
  double planning_margin_m = 0.075;
  /// When no path exists with the above, the costmap is rebuilt once for the
  /// inscribed radius + this (narrow doors, polygon robots); the controller
  /// then relies on its exact footprint check.
  double narrow_margin_m = 0.0;
  double narrow_scan_margin_m = 0.02;  ///< the controller's scan margin once narrowed
  /// Plan around live marks with the static inflation. Keeps paths off the
  /// corners of unmapped walls, but swerves widely round pedestrians (measured:
  /// 1 collision episode in crossing_pedestrians with it, 0 without).
  bool inflate_marks = false;
  double local_window_m = 8.0;          ///< controller's rolling costmap
  double blocked_check_period_s = 0.5;  ///< how often the path is checked against the live costmap
  double replan_period_s = 0.0;         ///< unconditional replanning period (0 = only when blocked)
  int max_no_legal_cycles = 10;         ///< cycles without a legal rollout before recovering
  int max_recoveries = 6;               ///< consecutive recoveries without progress before "stuck"
  double recovery_reset_m = 1.0;        ///< travel after a recovery that resets the count
  /// A recovery that has moved the base less than 2 cm and 2 deg after this
  /// long ends there as "stalled" (the base does not follow the commands).
  double recovery_stall_s = 2.0;
  /// Stalled recoveries in a row that fail the request as stuck (0 = only
  /// max_recoveries counts): a base that does not move is reported in about
  /// time_allowance_s + this x (recovery_stall_s + time_allowance_s), not after max_recoveries full cycles.
  int max_stalled_recoveries = 2;
  double time_limit_s = 0.0;            ///< whole-request budget (0 = none)
  int scan_bins = 360;                  ///< bearing bins of the pseudo-scan built from obstacle points
  /// Approaching a goal the speed is capped at sqrt(2 a d) (d: distance left),
  /// so the robot can stop (and turn) there; 0 = no cap.
  double approach_decel_mps2 = 0.5;
  double replan_jump_m = 0.5;           ///< a pose jump this large between cycles (relocalization) replans
  bool use_robot_limits = true;         ///< take DWA/recovery limits from the robot model
  /// While the localizer reports lost: stop, then spin in place at this yaw
  /// rate (collision-checked against the scan) so the relocalizer sees new
  /// views; 0 = stand still.
  double lost_rotate_w_radps = 0.5;
  double lost_timeout_s = 30.0;         ///< lost this long: fail with "localization lost" (0 = never)
  /// A new path that leaves this far off the robot's heading is first turned
  /// to in place (Nav2's rotation shim): DWA's critics can deadlock when the
  /// goal field and the path pull different ways (symmetric routes); 0 = never.
  double align_to_path_deg = 30.0;

  template <class V>
  void visit(V& v) {
    v.field("planning_margin_m", planning_margin_m, "inflation beyond the circumscribed radius",
            config::nonNegative());
    v.field("narrow_margin_m", narrow_margin_m, "inflation beyond the inscribed radius when nothing else passes",
            config::nonNegative());
    v.field("narrow_scan_margin_m", narrow_scan_margin_m, "controller scan margin once the costmap is narrowed",
            config::nonNegative());
    v.field("inflate_marks", inflate_marks, "plan around live marks with the static inflation");
    v.field("local_window_m", local_window_m, "size of the controller's rolling costmap", config::positive());
    v.field("blocked_check_period_s", blocked_check_period_s, "period of the blocked-path check",
            config::positive());
    v.field("replan_period_s", replan_period_s, "unconditional replanning period, 0 = only when blocked",
            config::nonNegative());
    v.field("max_no_legal_cycles", max_no_legal_cycles, "cycles without a legal rollout before recovering",
            config::between(1, 10000));
    v.field("max_recoveries", max_recoveries, "consecutive recoveries before failing as stuck",
            config::between(0, 1000));
    v.field("recovery_reset_m", recovery_reset_m, "travel after a recovery that resets the count",
            config::positive());
    v.field("recovery_stall_s", recovery_stall_s, "a recovery that has not moved the base after this long ends as stalled",
            config::positive());
    v.field("max_stalled_recoveries", max_stalled_recoveries,
            "stalled recoveries in a row that fail as stuck, 0 = only max_recoveries", config::between(0, 1000));
    v.field("time_limit_s", time_limit_s, "budget of one request, 0 = none", config::nonNegative());
    v.field("scan_bins", scan_bins, "bearing bins of the pseudo-scan fed to the dynamic layer",
            config::between(8, 100000));
    v.field("approach_decel_mps2", approach_decel_mps2, "deceleration the speed cap near a goal allows, 0 = none",
            config::nonNegative());
    v.field("replan_jump_m", replan_jump_m, "pose jump between cycles that replans (relocalization)",
            config::positive());
    v.field("use_robot_limits", use_robot_limits, "take velocity/acceleration limits from the robot model");
    v.field("lost_rotate_w_radps", lost_rotate_w_radps, "yaw rate of the spin in place while lost, 0 = stand still",
            config::nonNegative());
    v.field("lost_timeout_s", lost_timeout_s, "lost this long fails as localization lost, 0 = never",
            config::nonNegative());
    v.field("align_to_path_deg", align_to_path_deg, "turn in place first to a new path this far off the heading, 0 = never",
            config::between(0, 180));
  }
  void validate() const {}
};

/// Every section the navigator reads.
struct NavigatorConfig {
  NavigatorParams navigator;
  planning::InflationParams inflation;
  planning::DynamicLayerParams dynamic_layer;
  planning::AStarParams astar;
  planning::PathSmootherParams smoother;
  control::DwaParams dwa;
  control::CriticParams critics;
  control::OscillationParams oscillation;
  control::ProgressCheckerParams progress;
  control::RotateRecoveryParams rotate_recovery;
  control::BackUpRecoveryParams backup_recovery;
  LocalizerParams localizer;  ///< pose_source = localization in the simulator
};

/// Loads [navigator] [inflation] [dynamic_layer] [astar] [smoother] [dwa]
/// [critics] [oscillation] [progress] [rotate_recovery] [backup_recovery] [localizer]
/// strictly (missing sections keep defaults) and calls loader.finish().
NavigatorConfig loadNavigatorConfig(config::Loader& loader);

}  // namespace slamnav::navigation
