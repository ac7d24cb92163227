// mrpt::nav::CRobot2NavInterface over a MotionCommandSink, with the two safety
// rules of a live robot:
//  - watchdog: a moving base with no new command for watchdog_ms is stopped
//    (the navigator hung, the main loop stalled);
//  - emergency stop: while a required sensor is lost the base is stopped and
//    commands are refused; it is released once the sensors are healthy again.
// tick(now) applies the watchdog; startWatchdogThread() calls it from its own
// thread so that it holds even when the main loop blocks. The clock is
// injected (tests drive it by hand).
#pragma once

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "slamnav/config/Field.h"
#include "slamnav/live/MotionCommandSink.h"

namespace mrpt::nav {
class CRobot2NavInterface;
}

namespace slamnav::live {

/// [base]
struct BaseParams {
  std::string type = "none";
  int watchdog_ms = 500;
  bool estop_on_sensor_loss = true;
  double sim_start_x_m = 0, sim_start_y_m = 0, sim_start_yaw_deg = 0;  ///< true start pose of type = sim

  template <class V>
  void visit(V& v) {
    v.field("type", type, "robot base: none (mapping only) | sim (simulated diff-drive base, for tests)",
            config::Choices{{"none", "sim"}});
    v.field("watchdog_ms", watchdog_ms, "a moving base without a new command for this long is stopped",
            config::between(1, 60000));
    v.field("estop_on_sensor_loss", estop_on_sensor_loss,
            "stop the base and refuse commands while a required device is lost ([live] sensor_timeout_ms)");
    v.field("sim_start_x_m", sim_start_x_m, "type = sim: true start position x in the simulated world");
    v.field("sim_start_y_m", sim_start_y_m, "type = sim: true start position y in the simulated world");
    v.field("sim_start_yaw_deg", sim_start_yaw_deg, "type = sim: true start heading");
  }
  void validate() const {}
};

struct BaseCounters {
  std::size_t commands = 0, refused = 0, watchdog_stops = 0, estops = 0, releases = 0;
};

class BaseAdapter {
 public:
  using ClockFn = std::function<double()>;
  using PoseFn = std::function<std::optional<common::Pose2>()>;  ///< T_map_base now (nullopt: lost)
  using ObstaclesFn = std::function<std::vector<Eigen::Vector2d>()>;  ///< points in the base frame

  BaseAdapter(MotionCommandSink& sink, const BaseParams& params, ClockFn clock);
  ~BaseAdapter();

  /// The navigator's view of the base.
  mrpt::nav::CRobot2NavInterface& robot();
  void setPoseSource(PoseFn f);
  void setObstacleSource(ObstaclesFn f);

  /// Command the base (refused during an emergency stop).
  bool command(double v_mps, double w_radps);
  void stop(bool emergency);
  /// Apply the watchdog at `now_s`.
  void tick(double now_s);
  void startWatchdogThread(int period_ms);
  /// Report sensor health: `lost` names the required devices without data (empty: healthy).
  void setSensorLoss(const std::vector<std::string>& lost, double now_s);

  bool emergencyStopped() const;
  BaseCounters counters() const;
  std::vector<std::string> events() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace slamnav::live
