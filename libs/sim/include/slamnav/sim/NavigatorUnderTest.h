// What the scenario runner needs from a navigator: start a request, run one
// control cycle, say whether it is still going, arrived or gave up (and why).
// The navigator talks to the robot only through mrpt::nav::CRobot2NavInterface.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "slamnav/common/Pose2.h"
#include "slamnav/sim/Simulator.h"

namespace mrpt::nav {
class CRobot2NavInterface;
}

namespace slamnav::sim {

struct NavGoal {
  double x = 0, y = 0;
  double tolerance_m = 0.3;
  std::optional<double> yaw_rad;    ///< heading to end with (none: any)
  double yaw_tolerance_rad = 0.17;
};

/// What a navigator is told at the start of a run: the goals, the prior map
/// (for planners), the robot model and the pose it starts from.
struct NavRequest {
  std::vector<NavGoal> goals;
  const WorldMap* map = nullptr;
  RobotParams robot;
  common::Pose2 T_map_start;
};

enum class NavState { Running, Arrived, Failed };

struct NavStatus {
  NavState state = NavState::Running;
  std::string reason;  ///< why it failed (the navigator's own words)
};

class NavigatorUnderTest {
 public:
  virtual ~NavigatorUnderTest() = default;
  virtual std::string name() const = 0;
  /// Begin navigating; expected failures (no path) are reported by the next step().
  virtual void start(const NavRequest& request) = 0;
  /// One control cycle at the current simulated time.
  virtual NavStatus step() = 0;
};

/// Builds a navigator bound to the robot interface of one run.
using NavigatorFactory = std::function<std::unique_ptr<NavigatorUnderTest>(mrpt::nav::CRobot2NavInterface&)>;

}  // namespace slamnav::sim
