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
  /// One cycle; a robot interface that cannot report its pose or obstacles stops the robot.
  NavOutput step();
  const NavigatorCore& core() const { return *core_; }

 private:
  mrpt::nav::CRobot2NavInterface& robot_;
  std::unique_ptr<NavigatorCore> core_;
  bool ended_ = false;  ///< the terminal stop was sent
};

}  // namespace slamnav::navigation
