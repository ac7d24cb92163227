#include "slamnav/sim/SimRobotInterface.h"

#include <mrpt/core/Clock.h>
#include <mrpt/kinematics/CVehicleVelCmd_DiffDriven.h>
#include <mrpt/maps/CSimplePointsMap.h>
#include <mrpt/obs/CObservation2DRangeScan.h>

#include <cmath>
#include <stdexcept>

namespace slamnav::sim {

PoseSource poseSourceFromName(const std::string& name) {
  if (name == "ground_truth") return PoseSource::GroundTruth;
  if (name == "odometry") return PoseSource::Odometry;
  if (name == "localization") return PoseSource::Localization;
  throw std::invalid_argument("unknown pose source '" + name + "'");
}

SimRobotInterface::SimRobotInterface(Simulator& sim, PoseSource source, const LocalizationNoiseParams& noise)
    : sim_(sim), source_(source), noise_(noise), rng_(noise.seed) {
  setMinLoggingLevel(mrpt::system::LVL_WARN);  // MRPT's "watchdog not implemented" notes
  localizer_ = [this](const Simulator& s) {
    std::normal_distribution<double> n01(0.0, 1.0);
    const auto& T = s.robot().T_world_base();
    LocalizationReport r;
    r.T_map_base = common::Pose2(T.x + noise_.xy_std_m * n01(rng_), T.y + noise_.xy_std_m * n01(rng_),
                                 T.yaw + noise_.yaw_std_deg * M_PI / 180.0 * n01(rng_));
    r.state = "stand-in";
    return r;
  };
}

void SimRobotInterface::updateLocalization() {
  if (source_ != PoseSource::Localization || report_time_s_ == sim_.time()) return;
  report_ = localizer_(sim_);
  report_time_s_ = sim_.time();
}

common::Pose2 SimRobotInterface::reportedPose() {
  switch (source_) {
    case PoseSource::GroundTruth: return sim_.robot().T_world_base();
    case PoseSource::Odometry: return sim_.robot().T_odom_base();
    case PoseSource::Localization: return report_.T_map_base;
  }
  return sim_.robot().T_world_base();
}

bool SimRobotInterface::getCurrentPoseAndSpeeds(mrpt::math::TPose2D& curPose, mrpt::math::TTwist2D& curVelGlobal,
                                                mrpt::system::TTimeStamp& timestamp, mrpt::math::TPose2D& curOdometry,
                                                std::string& frame_id) {
  updateLocalization();
  if (source_ == PoseSource::Localization && !report_.valid) return false;  // lost: no pose to give
  last_reported_ = reportedPose();
  truth_at_report_ = sim_.robot().T_world_base();
  curPose = {last_reported_.x, last_reported_.y, last_reported_.yaw};
  // The body twist rotated into the frame of the reported pose.
  const double v = sim_.robot().v();
  curVelGlobal = {v * std::cos(last_reported_.yaw), v * std::sin(last_reported_.yaw), sim_.robot().w()};
  const auto& odo = sim_.robot().T_odom_base();
  curOdometry = {odo.x, odo.y, odo.yaw};
  timestamp = mrpt::Clock::fromDouble(sim_.stamp());
  frame_id = "map";
  return true;
}

bool SimRobotInterface::changeSpeeds(const mrpt::kinematics::CVehicleVelCmd& vel_cmd) {
  const auto* cmd = dynamic_cast<const mrpt::kinematics::CVehicleVelCmd_DiffDriven*>(&vel_cmd);
  if (!cmd) {
    log("rejected a non differential-drive velocity command");
    return false;
  }
  sim_.command(cmd->lin_vel, cmd->ang_vel);
  return true;
}

bool SimRobotInterface::stop(bool isEmergencyStop) {
  if (isEmergencyStop) log("emergency stop");
  sim_.command(0, 0);
  return true;
}

mrpt::kinematics::CVehicleVelCmd::Ptr SimRobotInterface::getStopCmd() {
  auto cmd = std::make_shared<mrpt::kinematics::CVehicleVelCmd_DiffDriven>();
  cmd->setToStop();
  return cmd;
}

mrpt::kinematics::CVehicleVelCmd::Ptr SimRobotInterface::getEmergencyStopCmd() { return getStopCmd(); }

bool SimRobotInterface::senseObstacles(mrpt::maps::CSimplePointsMap& obstacles, mrpt::system::TTimeStamp& timestamp) {
  const auto scan = sim_.scan();
  obstacles.clear();
  obstacles.insertionOptions.minDistBetweenLaserPoints = 0;
  obstacles.loadFromRangeScan(*scan);  // points in the base frame
  timestamp = scan->timestamp;
  return true;
}

double SimRobotInterface::getNavigationTime() { return sim_.time() - nav_time_start_s_; }
void SimRobotInterface::resetNavigationTimer() { nav_time_start_s_ = sim_.time(); }

void SimRobotInterface::sendWaypointReachedEvent(int index, bool reached) {
  log("waypoint " + std::to_string(index) + (reached ? " reached" : " skipped"));
}

}  // namespace slamnav::sim
