#include "slamnav/live/BaseAdapter.h"

#include <mrpt/kinematics/CVehicleVelCmd_DiffDriven.h>
#include <mrpt/maps/CSimplePointsMap.h>
#include <mrpt/nav/reactive/CRobot2NavInterface.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <mutex>
#include <thread>

namespace slamnav::live {

namespace {

/// The MRPT face of the adapter: every call goes to BaseAdapter.
class Robot : public mrpt::nav::CRobot2NavInterface {
 public:
  Robot(BaseAdapter& base, MotionCommandSink& sink, BaseAdapter::ClockFn& clock, BaseAdapter::PoseFn& pose,
        BaseAdapter::ObstaclesFn& obstacles, std::atomic<int>& watchdog_override_ms)
      : base_(base), sink_(sink), clock_(clock), pose_(pose), obstacles_(obstacles),
        watchdog_override_ms_(watchdog_override_ms) {}

  bool getCurrentPoseAndSpeeds(mrpt::math::TPose2D& pose, mrpt::math::TTwist2D& vel, mrpt::system::TTimeStamp& stamp,
                               mrpt::math::TPose2D& odo, std::string& frame_id) override {
    const BaseOdometry o = sink_.odometry();
    const auto T = pose_ ? pose_() : std::optional<common::Pose2>(o.T_odom_base);
    if (!T) return false;
    pose = mrpt::math::TPose2D(T->x, T->y, T->yaw);
    odo = mrpt::math::TPose2D(o.T_odom_base.x, o.T_odom_base.y, o.T_odom_base.yaw);
    vel = mrpt::math::TTwist2D(o.v_mps * std::cos(T->yaw), o.v_mps * std::sin(T->yaw), o.w_radps);
    stamp = mrpt::Clock::fromDouble(clock_());
    frame_id = pose_ ? "map" : "odom";
    return true;
  }
  bool changeSpeeds(const mrpt::kinematics::CVehicleVelCmd& cmd) override {
    const auto* dd = dynamic_cast<const mrpt::kinematics::CVehicleVelCmd_DiffDriven*>(&cmd);
    if (!dd) return false;
    return base_.command(dd->lin_vel, dd->ang_vel);
  }
  bool stop(bool emergency) override {
    base_.stop(emergency);
    return true;
  }
  mrpt::kinematics::CVehicleVelCmd::Ptr getEmergencyStopCmd() override { return getStopCmd(); }
  mrpt::kinematics::CVehicleVelCmd::Ptr getStopCmd() override {
    return std::make_shared<mrpt::kinematics::CVehicleVelCmd_DiffDriven>();
  }
  bool startWatchdog(float T_ms) override {
    watchdog_override_ms_ = static_cast<int>(T_ms);
    return true;
  }
  bool stopWatchdog() override {
    watchdog_override_ms_ = 0;
    return true;
  }
  bool senseObstacles(mrpt::maps::CSimplePointsMap& points, mrpt::system::TTimeStamp& stamp) override {
    points.clear();
    if (obstacles_)
      for (const auto& p : obstacles_()) points.insertPoint(static_cast<float>(p.x()), static_cast<float>(p.y()), 0);
    stamp = mrpt::Clock::fromDouble(clock_());
    return true;
  }
  double getNavigationTime() override { return clock_() - nav_start_s_; }
  void resetNavigationTimer() override { nav_start_s_ = clock_(); }

 private:
  BaseAdapter& base_;
  MotionCommandSink& sink_;
  BaseAdapter::ClockFn& clock_;
  BaseAdapter::PoseFn& pose_;
  BaseAdapter::ObstaclesFn& obstacles_;
  std::atomic<int>& watchdog_override_ms_;
  double nav_start_s_ = 0;
};

}  // namespace

struct BaseAdapter::Impl {
  MotionCommandSink& sink;
  BaseParams params;
  ClockFn clock;
  PoseFn pose;
  ObstaclesFn obstacles;
  std::atomic<int> watchdog_override_ms{-1};  ///< -1: params; 0: disabled by the navigator
  std::unique_ptr<Robot> robot;
  mutable std::mutex mutex;
  BaseCounters counters;
  std::vector<std::string> events;
  bool moving = false, estop = false;
  double last_command_s = 0;
  std::thread watchdog;
  std::mutex wake_mutex;
  std::condition_variable wake;
  bool quit = false;

  Impl(MotionCommandSink& s, const BaseParams& p, ClockFn c) : sink(s), params(p), clock(std::move(c)) {}

  void event(double t, const std::string& what) { events.push_back("t=" + std::to_string(t) + " s: " + what); }
  double watchdogSeconds() const {
    const int o = watchdog_override_ms;
    return (o < 0 ? params.watchdog_ms : o) * 1e-3;
  }
};

BaseAdapter::BaseAdapter(MotionCommandSink& sink, const BaseParams& params, ClockFn clock)
    : impl_(std::make_unique<Impl>(sink, params, std::move(clock))) {
  impl_->robot = std::make_unique<Robot>(*this, sink, impl_->clock, impl_->pose, impl_->obstacles,
                                         impl_->watchdog_override_ms);
}

BaseAdapter::~BaseAdapter() {
  {
    std::lock_guard<std::mutex> lock(impl_->wake_mutex);
    impl_->quit = true;
  }
  impl_->wake.notify_all();
  if (impl_->watchdog.joinable()) impl_->watchdog.join();
}

mrpt::nav::CRobot2NavInterface& BaseAdapter::robot() { return *impl_->robot; }
void BaseAdapter::setPoseSource(PoseFn f) { impl_->pose = std::move(f); }
void BaseAdapter::setObstacleSource(ObstaclesFn f) { impl_->obstacles = std::move(f); }

bool BaseAdapter::command(double v, double w) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  if (impl_->estop) {
    ++impl_->counters.refused;
    impl_->sink.stop(true);
    return false;
  }
  impl_->sink.setVelocity(v, w);
  ++impl_->counters.commands;
  impl_->moving = v != 0 || w != 0;
  impl_->last_command_s = impl_->clock();
  return true;
}

void BaseAdapter::stop(bool emergency) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  impl_->sink.stop(emergency);
  impl_->moving = false;
}

void BaseAdapter::tick(double now_s) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  const double limit = impl_->watchdogSeconds();
  if (!impl_->moving || limit <= 0 || now_s - impl_->last_command_s <= limit) return;
  impl_->sink.stop(false);
  impl_->moving = false;
  ++impl_->counters.watchdog_stops;
  impl_->event(now_s, "watchdog: no command for " + std::to_string(now_s - impl_->last_command_s) + " s, base stopped");
}

void BaseAdapter::startWatchdogThread(int period_ms) {
  if (impl_->watchdog.joinable()) return;
  impl_->watchdog = std::thread([this, period_ms] {
    std::unique_lock<std::mutex> lock(impl_->wake_mutex);
    while (!impl_->quit) {
      impl_->wake.wait_for(lock, std::chrono::milliseconds(period_ms), [&] { return impl_->quit; });
      if (impl_->quit) break;
      lock.unlock();
      tick(impl_->clock());
      lock.lock();
    }
  });
}

void BaseAdapter::setSensorLoss(const std::vector<std::string>& lost, double now_s) {
  if (!impl_->params.estop_on_sensor_loss) return;
  std::lock_guard<std::mutex> lock(impl_->mutex);
  if (!lost.empty() && !impl_->estop) {
    impl_->estop = true;
    impl_->moving = false;
    impl_->sink.stop(true);
    ++impl_->counters.estops;
    std::string names;
    for (const auto& n : lost) names += (names.empty() ? "" : ", ") + n;
    impl_->event(now_s, "emergency stop: lost " + names);
  } else if (lost.empty() && impl_->estop) {
    impl_->estop = false;
    ++impl_->counters.releases;
    impl_->event(now_s, "emergency stop released: sensors back");
  }
}

bool BaseAdapter::emergencyStopped() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->estop;
}
BaseCounters BaseAdapter::counters() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->counters;
}
std::vector<std::string> BaseAdapter::events() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->events;
}

}  // namespace slamnav::live
