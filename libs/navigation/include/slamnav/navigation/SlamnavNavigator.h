// Our navigator as the scenario runner's NavigatorUnderTest: the prior map
// and robot model of the request become the costmap and footprint.
#pragma once

#include <memory>

#include "slamnav/navigation/Navigator.h"
#include "slamnav/sim/NavigatorUnderTest.h"

namespace slamnav::navigation {

class SlamnavNavigator : public sim::NavigatorUnderTest {
 public:
  SlamnavNavigator(mrpt::nav::CRobot2NavInterface& robot, NavigatorConfig config);

  std::string name() const override { return "slamnav (A* + DWA)"; }
  void start(const sim::NavRequest& request) override;
  sim::NavStatus step() override;
  /// nullptr before start().
  const Navigator* navigator() const { return nav_.get(); }

 private:
  mrpt::nav::CRobot2NavInterface& robot_;
  NavigatorConfig config_;
  std::unique_ptr<Navigator> nav_;
};

/// The robot's outline and limits applied to a configuration (use_robot_limits).
planning::Footprint footprintOf(const sim::RobotParams& robot);
NavigatorConfig withRobotLimits(NavigatorConfig c, const sim::RobotParams& robot);

sim::NavigatorFactory slamnavFactory(const NavigatorConfig& config);

}  // namespace slamnav::navigation
