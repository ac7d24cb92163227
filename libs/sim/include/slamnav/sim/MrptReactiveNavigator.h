// The benchmark peer: MRPT's CReactiveNavigationSystem (PTG-based reactive
// navigation), either heading straight for the goals or following waypoints
// of MRPT's wavefront grid planner (PlannerSimple2D) computed on the prior map.
#pragma once

#include <memory>
#include <string>

#include "slamnav/sim/NavigatorUnderTest.h"

namespace mrpt::nav {
class CReactiveNavigationSystem;
}

namespace slamnav::sim {

struct MrptReactiveOptions {
  /// CHolonomicFullEval (MRPT's default), CHolonomicND or CHolonomicVFF.
  std::string holonomic_method = "CHolonomicFullEval";
  bool use_planner = false;  ///< follow PlannerSimple2D waypoints
  /// MRPT's own example configuration, used as is except for robot limits and shape.
  std::string config_file = "/usr/share/mrpt/config_files/navigation-ptgs/reactive2d_config.ini";
  std::string ptg_cache_dir;           ///< where MRPT caches PTG collision grids ("" = no cache)
  double waypoint_spacing_m = 1.0;     ///< PlannerSimple2D minStepInReturnedPath
  double waypoint_tolerance_m = 0.5;   ///< intermediate waypoints count as reached within this
  /// Safety margin added to the footprint MRPT is told about (its PTGs plan
  /// paths that touch obstacles exactly otherwise).
  double shape_margin_m = 0.03;
};

class MrptReactiveNavigator : public NavigatorUnderTest {
 public:
  MrptReactiveNavigator(mrpt::nav::CRobot2NavInterface& robot, MrptReactiveOptions options);
  ~MrptReactiveNavigator() override;

  std::string name() const override;
  void start(const NavRequest& request) override;
  NavStatus step() override;

 private:
  void configure(const RobotParams& robot);

  mrpt::nav::CRobot2NavInterface& robot_;
  MrptReactiveOptions options_;
  std::unique_ptr<mrpt::nav::CReactiveNavigationSystem> nav_;
  std::string plan_failure_;
  bool started_ = false;
  bool seen_navigating_ = false;
};

/// A factory for the runner.
NavigatorFactory mrptReactiveFactory(const MrptReactiveOptions& options);

}  // namespace slamnav::sim
