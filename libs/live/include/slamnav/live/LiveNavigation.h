// Navigation on the prior map during a live run: libs/navigation's Navigator
// (NavigatorCore: A* on the map's costmap, DWA, recoveries; the one the
// simulator benchmark runs) drives the robot only through the BaseAdapter's
// CRobot2NavInterface; the adapter's pose comes from LiveLocalization (the
// localized pose moved by the odometry since the last scan) and its obstacles
// are the last scan's points (the costmap's dynamic layer).
// Goals run one after another; each ends arrived or failed with a typed
// reason (the navigator's, or emergency stop / interrupted / duration
// reached / localization not available), its time and path length (with the
// optimal length on the map for the robot's radius). With a simulated base the
// true trajectory is checked too: final distance to the goal, clearance and
// collisions against the map, localization error. navigation.json holds it all.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "slamnav/common/Json.h"
#include "slamnav/live/BaseAdapter.h"
#include "slamnav/live/Goals.h"
#include "slamnav/live/LiveParams.h"
#include "slamnav/navigation/NavigatorParams.h"
#include "slamnav/sim/Simulator.h"

namespace slamnav::navigation {
class Navigator;
}

namespace slamnav::live {

class LiveLocalization;
class SimBase;

struct GoalOutcome {
  LiveGoal goal;
  std::string outcome = "not attempted";  ///< arrived | failed | not attempted
  std::string reason;                     ///< failed: goal occupied, no path, stuck, timed out, emergency stop, ...
  std::string detail;
  double time_s = 0, path_length_m = 0;
  std::optional<double> optimal_length_m;  ///< shortest path on the map for the robot's radius
  double final_error_m = -1;               ///< localized pose to the goal at the end
  std::optional<double> true_final_error_m;  ///< simulated base: true pose to the goal
  int plans = 0, recoveries = 0;
};

struct NavigationTimings {
  std::size_t cycles = 0;
  double cpu_ms_sum = 0, cpu_ms_max = 0;
  double cpuMsMean() const { return cycles ? cpu_ms_sum / cycles : 0.0; }
};

class LiveNavigation {
 public:
  /// `truth`: the simulated base when there is one (ground-truth checks), else nullptr.
  LiveNavigation(const navigation::NavigatorConfig& config, const sim::RobotParams& robot, const LiveParams& live,
                 std::shared_ptr<const sim::WorldMap> map, std::vector<LiveGoal> goals, BaseAdapter& base,
                 const LiveLocalization& localization, std::shared_ptr<SimBase> truth);
  ~LiveNavigation();

  /// Control period ([dwa] control_period_s).
  double periodS() const { return period_s_; }
  /// One control cycle at host time `now_s`.
  void step(double now_s);
  /// End the current goal as failed for `reason` (the rest are not attempted); stops the base.
  void abort(const std::string& reason, const std::string& detail, double now_s);
  bool done() const { return current_ >= goals_.size(); }
  std::size_t arrived() const;
  const std::vector<GoalOutcome>& goals() const { return goals_; }
  /// "goal 1/2 following 3.4 m" for the status line.
  std::string statusText() const;
  common::Json report() const;

 private:
  void startGoal(double now_s);
  void endGoal(const std::string& outcome, const std::string& reason, const std::string& detail, double now_s);
  void sampleTruth(double now_s);

  navigation::NavigatorConfig config_;
  sim::RobotParams robot_;
  LiveParams live_;
  std::shared_ptr<const sim::WorldMap> map_;
  std::vector<float> distance_;  ///< obstacle distance of the map (optimal lengths)
  std::vector<GoalOutcome> goals_;
  BaseAdapter& base_;
  const LiveLocalization& loc_;
  std::shared_ptr<SimBase> truth_;
  std::unique_ptr<navigation::Navigator> nav_;
  double period_s_ = 0.1;
  std::size_t current_ = 0;
  bool active_ = false;
  double goal_start_s_ = 0, waiting_since_s_ = -1;
  std::optional<common::Pose2> last_pose_, last_true_;
  std::string phase_ = "waiting for localization";
  NavigationTimings timings_;
  // Ground truth of a simulated base over the whole run.
  double min_clearance_m_ = 1e9, true_path_m_ = 0, loc_error_sum_m_ = 0, loc_error_max_m_ = 0;
  int collisions_ = 0, loc_error_samples_ = 0;
  bool touching_ = false;
};

}  // namespace slamnav::live
