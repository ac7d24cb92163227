#include "slamnav/sim/MrptReactiveNavigator.h"

#include <stdexcept>

#include <mrpt/config/CConfigFile.h>
#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/math/CPolygon.h>
#include <mrpt/nav/planners/PlannerSimple2D.h>
#include <mrpt/nav/reactive/CReactiveNavigationSystem.h>

#include <cmath>
#include <deque>
#include <functional>
#include <fstream>

#include "slamnav/common/AtomicFile.h"
#include "slamnav/common/Error.h"

namespace slamnav::sim {
namespace {

// Inscribed radius of the footprint as seen from the base origin.
double footprintRadius(const RobotParams& robot) {
  const Shape2 s = robot.shape();
  return s.isCircle() ? s.radius() : -s.signedDistance({0, 0});
}

// MRPT's diff-drive PTGs check collisions against a polygon only (a circular
// radius is ignored by them): a circle becomes a circumscribed 16-gon. The
// margin grows the shape outward from its centre.
mrpt::math::CPolygon mrptShape(const Shape2& shape, double margin_m) {
  mrpt::math::CPolygon poly;
  if (shape.isCircle()) {
    const int n = 16;
    const double R = (shape.radius() + margin_m) / std::cos(M_PI / n);
    for (int i = 0; i < n; ++i) poly.AddVertex(R * std::cos(2 * M_PI * i / n), R * std::sin(2 * M_PI * i / n));
    return poly;
  }
  for (const auto& p : shape.vertices()) {
    const Eigen::Vector2d d = p - shape.center();
    const Eigen::Vector2d q = p + d.normalized() * margin_m * std::sqrt(2.0);  // exact for boxes
    poly.AddVertex(q.x(), q.y());
  }
  return poly;
}

// PTG collision grids depend on the shape: one cache folder per shape.
std::string cacheDirFor(const std::string& base, const mrpt::math::CPolygon& shape) {
  std::string key;
  for (size_t i = 0; i < shape.size(); ++i)
    key += std::to_string(std::lround(shape.GetVertex_x(i) * 1000)) + "," + std::to_string(std::lround(shape.GetVertex_y(i) * 1000)) + ";";
  return base + "/shape_" + std::to_string(std::hash<std::string>{}(key) % 1000000007ULL);
}

}  // namespace

MrptReactiveNavigator::MrptReactiveNavigator(mrpt::nav::CRobot2NavInterface& robot, MrptReactiveOptions options)
    : robot_(robot), options_(std::move(options)) {}

MrptReactiveNavigator::~MrptReactiveNavigator() = default;

std::string MrptReactiveNavigator::name() const {
  return "MRPT reactive (" + options_.holonomic_method + (options_.use_planner ? ") + PlannerSimple2D" : ")");
}

void MrptReactiveNavigator::configure(const RobotParams& robot) {
  if (!std::ifstream(options_.config_file))
    throw common::Error(options_.config_file + ": MRPT reactive navigation config not found (package mrpt-common)");
  mrpt::config::CConfigFile cfg(options_.config_file);
  const std::string v = std::to_string(robot.limits.max_v_mps), w = std::to_string(robot.limits.max_w_degps);
  cfg.write("CAbstractPTGBasedReactive", "holonomic_method", options_.holonomic_method);
  cfg.write("CAbstractPTGBasedReactive", "robotMax_V_mps", v);
  cfg.write("CAbstractPTGBasedReactive", "robotMax_W_degps", w);
  const auto shape = mrptShape(robot.shape(), options_.shape_margin_m);
  if (!options_.ptg_cache_dir.empty()) {
    const std::string dir = cacheDirFor(options_.ptg_cache_dir, shape);
    common::ensureDirectory(dir);
    cfg.write("CAbstractPTGBasedReactive", "ptg_cache_files_directory", dir);
  }
  const int n_ptg = cfg.read_int("CReactiveNavigationSystem", "PTG_COUNT", 0);
  for (int i = 0; i < n_ptg; ++i) {
    cfg.write("CReactiveNavigationSystem", "PTG" + std::to_string(i) + "_v_max_mps", v);
    cfg.write("CReactiveNavigationSystem", "PTG" + std::to_string(i) + "_w_max_dps", w);
  }
  cfg.discardSavingChanges();
  nav_ = std::make_unique<mrpt::nav::CReactiveNavigationSystem>(robot_, false, false);
  nav_->setMinLoggingLevel(mrpt::system::LVL_ERROR);
  // Its delay statistics are dumped to the console at destruction otherwise.
  const_cast<mrpt::system::CTimeLogger&>(nav_->getDelaysTimeLogger()).setMinLoggingLevel(mrpt::system::LVL_ERROR);
  nav_->loadConfigFile(cfg);
  nav_->changeRobotShape(shape);
  nav_->initialize();
}

void MrptReactiveNavigator::start(const NavRequest& request) {
  configure(request.robot);
  mrpt::nav::TWaypointSequence seq;
  mrpt::poses::CPose2D from(request.T_map_start.x, request.T_map_start.y, request.T_map_start.yaw);
  mrpt::nav::PlannerSimple2D planner;
  planner.robotRadius = static_cast<float>(footprintRadius(request.robot));
  planner.minStepInReturnedPath = static_cast<float>(options_.waypoint_spacing_m);
  for (size_t g = 0; g < request.goals.size(); ++g) {
    const auto& goal = request.goals[g];
    if (options_.use_planner) {
      std::deque<mrpt::math::TPoint2D> path;
      bool not_found = true;
      planner.computePath(request.map->grid(), from, mrpt::poses::CPose2D(goal.x, goal.y, 0), path, not_found);
      if (not_found) {
        plan_failure_ = "PlannerSimple2D found no path to goal " + std::to_string(g);
        return;
      }
      // The last point is the goal itself, added below with its own tolerance.
      for (size_t i = 0; i + 1 < path.size(); ++i)
        seq.waypoints.emplace_back(path[i].x, path[i].y, options_.waypoint_tolerance_m, true);
    }
    const bool last = g + 1 == request.goals.size();
    seq.waypoints.emplace_back(goal.x, goal.y, goal.tolerance_m, false, std::nullopt, last ? 0.0 : 1.0);
    from = mrpt::poses::CPose2D(goal.x, goal.y, 0);
  }
  nav_->navigateWaypoints(seq);
  started_ = true;
}

NavStatus MrptReactiveNavigator::step() {
  if (!plan_failure_.empty()) return {NavState::Failed, plan_failure_};
  if (!started_) return {NavState::Failed, "not started"};
  try {
    nav_->navigationStep();
  } catch (const std::exception& e) {
    // MRPT aborts the navigation when the robot gives no pose (a lost localizer): a failure, not a crash.
    std::string what = e.what();  // "==== MRPT exception ====\n<message>\nCall stack ..."
    if (what.rfind("==== MRPT exception ====", 0) == 0) what = what.substr(what.find('\n') + 1);
    what = what.substr(0, what.find('\n'));
    return {NavState::Failed, "MRPT exception: " + what};
  }
  using S = mrpt::nav::CAbstractNavigator;
  switch (nav_->getCurrentState()) {
    case S::NAV_ERROR: {
      const auto& why = nav_->getErrorReason();
      return {NavState::Failed, why.error_msg.empty() ? "NAV_ERROR" : why.error_msg};
    }
    case S::IDLE:
      if (nav_->getWaypointNavStatus().final_goal_reached) return {NavState::Arrived, ""};
      // The waypoint layer issues its first navigate() inside the first steps.
      if (!seen_navigating_) return {NavState::Running, ""};
      return {NavState::Failed, "went idle before the final goal"};
    default: seen_navigating_ = true; return {NavState::Running, ""};
  }
}

NavigatorFactory mrptReactiveFactory(const MrptReactiveOptions& options) {
  return [options](mrpt::nav::CRobot2NavInterface& robot) {
    return std::make_unique<MrptReactiveNavigator>(robot, options);
  };
}

}  // namespace slamnav::sim
