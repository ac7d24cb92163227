// The navigator on a robot: reads pose, speed and obstacles through
// mrpt::nav::CRobot2NavInterface, runs one NavigatorCore cycle, sends the
// command (changeSpeeds) or stops. The only place that touches the robot.
#pragma once

#include <memory>

#include "slamnav/navigation/NavigatorCore.h"

namespace mrpt::nav {
class CRobot2NavInterface;
}

namespace slamnav::navigation {

class Navigator {
 public:
  Navigator(mrpt::nav::CRobot2NavInterface& robot, std::unique_ptr<NavigatorCore> core);

  void navigateTo(std::vector<Goal> goals);
  /// One cycle; a robot interface that cannot report its obstacles stops the
  /// robot; one that reports obstacles but no pose (a lost localizer) gets the
  /// core's relocalizing behaviour (spin in place).
  NavOutput step();
  const NavigatorCore& core() const { return *core_; }

 private:
  mrpt::nav::CRobot2NavInterface& robot_;
  std::unique_ptr<NavigatorCore> core_;
  bool ended_ = false;  ///< the terminal stop was sent
  control::Velocity2 last_cmd_;  ///< the velocity estimate while no pose is reported
};

}  // namespace slamnav::navigation
