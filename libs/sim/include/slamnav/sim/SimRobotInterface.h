// mrpt::nav::CRobot2NavInterface over our Simulator: any navigator written
// against MRPT's robot interface drives the simulated robot, senses the
// simulated scan (static map and moving obstacles) and reads the pose from the
// chosen source (ground truth, drifting odometry or a localization estimate).
#pragma once

#include <mrpt/nav/reactive/CRobot2NavInterface.h>

#include <functional>
#include <random>
#include <string>
#include <vector>

#include "slamnav/config/Field.h"
#include "slamnav/sim/Simulator.h"

namespace slamnav::sim {

/// The [localization] section: error of the pose a localizer would report,
/// used when no real localizer is plugged in (pose_source = localization).
struct LocalizationNoiseParams {
  double xy_std_m = 0.05;
  double yaw_std_deg = 1.0;
  std::uint32_t seed = 3;
  /// Whether a plugged-in localizer is told the start pose ("known") or must
  /// find it by global relocalization ("unknown").
  std::string initial_pose = "known";

  template <class V>
  void visit(V& v) {
    v.field("xy_std_m", xy_std_m, "std of the reported position error", config::nonNegative());
    v.field("yaw_std_deg", yaw_std_deg, "std of the reported heading error", config::nonNegative());
    v.field("seed", seed, "random seed of the localization error");
    v.field("initial_pose", initial_pose, "start pose given to a real localizer or found by relocalization",
            config::Choices{{"known", "unknown"}});
  }
  void validate() const {}
};

enum class PoseSource { GroundTruth, Odometry, Localization };
PoseSource poseSourceFromName(const std::string& name);

/// What a localizer reports once per control cycle.
struct LocalizationReport {
  common::Pose2 T_map_base;
  double confidence = 1.0;  ///< in [0, 1]
  bool valid = true;        ///< false: pose unknown (lost); the navigator gets no pose and stops
  std::string state = "tracking";
  bool lost_event = false;             ///< declared lost in this cycle
  bool relocalized = false;            ///< global relocalization succeeded in this cycle
  std::string relocalization_failure;  ///< a relocalization attempt failed in this cycle: why
};

/// A localizer the navigator's pose comes from, called once per control cycle
/// after the scan. A real localizer must read only what a robot has:
/// sim.scan() and sim.robot().T_odom_base() (ground truth is there for the stand-in only).
using Localizer = std::function<LocalizationReport(Simulator&)>;

/// One event the navigator reported through the interface.
struct NavEvent {
  double t_s = 0;
  std::string what;
};

class SimRobotInterface : public mrpt::nav::CRobot2NavInterface {
 public:
  SimRobotInterface(Simulator& sim, PoseSource source, const LocalizationNoiseParams& noise);

  /// Replace the built-in noisy-ground-truth localizer (pose_source = localization).
  void setLocalizer(Localizer localizer) { localizer_ = std::move(localizer); }
  const std::vector<NavEvent>& events() const { return events_; }
  /// Run the localizer on the current scan (pose_source = localization; once per
  /// simulated instant: getCurrentPoseAndSpeeds calls it when the runner has not).
  void updateLocalization();
  const LocalizationReport& localization() const { return report_; }
  PoseSource source() const { return source_; }
  /// The pose the navigator was last given (to compare against ground truth).
  const common::Pose2& lastReportedPose() const { return last_reported_; }
  /// Ground truth at the instant of that report.
  const common::Pose2& truthAtLastReport() const { return truth_at_report_; }

  bool getCurrentPoseAndSpeeds(mrpt::math::TPose2D& curPose, mrpt::math::TTwist2D& curVelGlobal,
                               mrpt::system::TTimeStamp& timestamp, mrpt::math::TPose2D& curOdometry,
                               std::string& frame_id) override;
  bool changeSpeeds(const mrpt::kinematics::CVehicleVelCmd& vel_cmd) override;
  bool stop(bool isEmergencyStop = true) override;
  mrpt::kinematics::CVehicleVelCmd::Ptr getEmergencyStopCmd() override;
  mrpt::kinematics::CVehicleVelCmd::Ptr getStopCmd() override;
  bool senseObstacles(mrpt::maps::CSimplePointsMap& obstacles, mrpt::system::TTimeStamp& timestamp) override;
  double getNavigationTime() override;
  void resetNavigationTimer() override;

  void sendNavigationStartEvent() override { log("navigation start"); }
  void sendNavigationEndEvent() override { log("navigation end"); }
  void sendWaypointReachedEvent(int index, bool reached) override;
  void sendNewWaypointTargetEvent(int index) override { log("new waypoint target " + std::to_string(index)); }
  void sendNavigationEndDueToErrorEvent() override { log("navigation end due to error"); }
  void sendWaySeemsBlockedEvent() override { log("way seems blocked"); }
  void sendApparentCollisionEvent() override { log("apparent collision"); }
  void sendCannotGetCloserToBlockedTargetEvent() override { log("cannot get closer to blocked target"); }

 private:
  void log(const std::string& what) { events_.push_back({sim_.time(), what}); }
  common::Pose2 reportedPose();

  Simulator& sim_;
  PoseSource source_;
  LocalizationNoiseParams noise_;
  std::mt19937 rng_;
  Localizer localizer_;
  LocalizationReport report_;
  double report_time_s_ = -1;
  std::vector<NavEvent> events_;
  common::Pose2 last_reported_, truth_at_report_;
  double nav_time_start_s_ = 0;
};

}  // namespace slamnav::sim
