#include "slamnav/navigation/Navigator.h"

#include <mrpt/core/Clock.h>
#include <mrpt/kinematics/CVehicleVelCmd_DiffDriven.h>
#include <mrpt/maps/CSimplePointsMap.h>
#include <mrpt/nav/reactive/CRobot2NavInterface.h>

#include <cmath>

namespace slamnav::navigation {

namespace {

// Pose, base-frame speed and obstacle points now, or nullopt when the robot
// cannot tell. No pose (a lost localizer) but obstacles: pose_valid = false,
// the velocity is the last command sent and the stamp the obstacles'.
std::optional<NavInput> sense(mrpt::nav::CRobot2NavInterface& robot, const control::Velocity2& last_cmd) {
  mrpt::math::TPose2D pose, odo;
  mrpt::math::TTwist2D vel_global;
  mrpt::system::TTimeStamp stamp;
  std::string frame;
  NavInput in;
  if (robot.getCurrentPoseAndSpeeds(pose, vel_global, stamp, odo, frame)) {
    in.stamp_s = mrpt::Clock::toDouble(stamp);
    in.T_map_base = common::Pose2(pose.x, pose.y, pose.phi);
    in.velocity.v_mps = vel_global.vx * std::cos(pose.phi) + vel_global.vy * std::sin(pose.phi);
    in.velocity.w_radps = vel_global.omega;
  } else {
    in.pose_valid = false;
    in.velocity = last_cmd;
  }
  mrpt::maps::CSimplePointsMap points;
  mrpt::system::TTimeStamp obs_stamp;
  if (!robot.senseObstacles(points, obs_stamp)) return std::nullopt;
  if (!in.pose_valid) in.stamp_s = mrpt::Clock::toDouble(obs_stamp);
  in.obstacles_base.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    float x, y;
    points.getPoint(i, x, y);
    in.obstacles_base.emplace_back(x, y);
  }
  return in;
}

}  // namespace

Navigator::Navigator(mrpt::nav::CRobot2NavInterface& robot, std::unique_ptr<NavigatorCore> core)
    : robot_(robot), core_(std::move(core)) {}

void Navigator::navigateTo(std::vector<Goal> goals) {
  core_->setGoals(std::move(goals));
  ended_ = false;
  robot_.sendNavigationStartEvent();
}

NavOutput Navigator::step() {
  const auto in = sense(robot_, last_cmd_);
  if (!in) {
    robot_.stop(true);
    last_cmd_ = {};
    return {core_->phase(), FailureReason::None, "robot interface gave no obstacles", {}};
  }
  const NavOutput out = core_->step(*in);
  const bool terminal = out.phase == NavPhase::Arrived || out.phase == NavPhase::Failed;
  if (terminal || out.phase == NavPhase::Idle) {
    if (!ended_) {
      robot_.stop(false);
      last_cmd_ = {};
      if (out.phase == NavPhase::Arrived) robot_.sendNavigationEndEvent();
      if (out.phase == NavPhase::Failed) robot_.sendNavigationEndDueToErrorEvent();
    }
    ended_ = true;
    return out;
  }
  mrpt::kinematics::CVehicleVelCmd_DiffDriven cmd;
  cmd.lin_vel = out.cmd.v_mps;
  cmd.ang_vel = out.cmd.w_radps;
  robot_.changeSpeeds(cmd);
  last_cmd_ = out.cmd;
  return out;
}

}  // namespace slamnav::navigation
