#include "slamnav/navigation/SlamnavNavigator.h"

#include <cmath>

#include "slamnav/planning/MrptGridAdapter.h"

namespace slamnav::navigation {

planning::Footprint footprintOf(const sim::RobotParams& robot) {
  if (robot.footprint.empty()) return planning::Footprint::circle(robot.radius_m);
  std::vector<Eigen::Vector2d> v;
  for (std::size_t i = 0; i + 1 < robot.footprint.size(); i += 2) v.emplace_back(robot.footprint[i], robot.footprint[i + 1]);
  return planning::Footprint::polygon(std::move(v));
}

NavigatorConfig withRobotLimits(NavigatorConfig c, const sim::RobotParams& robot) {
  if (!c.navigator.use_robot_limits) return c;
  const auto& l = robot.limits;
  const double w = l.max_w_degps * M_PI / 180, aw = l.max_acc_degps2 * M_PI / 180;
  c.dwa.max_v_mps = l.max_v_mps, c.dwa.max_w_radps = w;
  c.dwa.acc_v_mps2 = l.max_acc_mps2, c.dwa.acc_w_radps2 = aw;
  c.rotate_recovery.rotate.max_w_radps = std::min(c.rotate_recovery.rotate.max_w_radps, w);
  c.rotate_recovery.rotate.acc_w_radps2 = std::min(c.rotate_recovery.rotate.acc_w_radps2, aw);
  c.backup_recovery.speed_mps = std::min(c.backup_recovery.speed_mps, l.max_v_mps);
  c.backup_recovery.acc_mps2 = std::min(c.backup_recovery.acc_mps2, l.max_acc_mps2);
  return c;
}

SlamnavNavigator::SlamnavNavigator(mrpt::nav::CRobot2NavInterface& robot, NavigatorConfig config)
    : robot_(robot), config_(std::move(config)) {}

void SlamnavNavigator::start(const sim::NavRequest& request) {
  const planning::OccupancyGrid prior = planning::fromMrpt(request.map->grid());
  auto core = std::make_unique<NavigatorCore>(withRobotLimits(config_, request.robot), prior,
                                              footprintOf(request.robot));
  nav_ = std::make_unique<Navigator>(robot_, std::move(core));
  std::vector<Goal> goals;
  for (const auto& g : request.goals)
    goals.push_back({Eigen::Vector2d(g.x, g.y), g.tolerance_m, g.yaw_rad, g.yaw_tolerance_rad});
  nav_->navigateTo(std::move(goals));
}

sim::NavStatus SlamnavNavigator::step() {
  if (!nav_) return {sim::NavState::Failed, "not started"};
  const NavOutput out = nav_->step();
  switch (out.phase) {
    case NavPhase::Arrived: return {sim::NavState::Arrived, ""};
    case NavPhase::Failed: return {sim::NavState::Failed, toString(out.reason) + " (" + out.detail + ")"};
    case NavPhase::Idle: return {sim::NavState::Failed, "idle without a goal"};
    default: return {sim::NavState::Running, ""};
  }
}

sim::NavigatorFactory slamnavFactory(const NavigatorConfig& config) {
  return [config](mrpt::nav::CRobot2NavInterface& robot) {
    return std::make_unique<SlamnavNavigator>(robot, config);
  };
}

}  // namespace slamnav::navigation
