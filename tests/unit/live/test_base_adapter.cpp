// BaseAdapter over the simulated base: commands reach the base through MRPT's
// CRobot2NavInterface, the watchdog stops a base left without commands, and
// sensor loss triggers an emergency stop that refuses commands until released.
#include <gtest/gtest.h>
#include <mrpt/kinematics/CVehicleVelCmd_DiffDriven.h>
#include <mrpt/nav/reactive/CRobot2NavInterface.h>

#include <chrono>
#include <thread>

#include "slamnav/live/BaseAdapter.h"
#include "slamnav/live/SimBase.h"

using namespace slamnav::live;

namespace {
struct FakeClock {
  double t = 0;
  BaseAdapter::ClockFn fn() {
    return [this] { return t; };
  }
};

mrpt::kinematics::CVehicleVelCmd_DiffDriven cmd(double v, double w) {
  mrpt::kinematics::CVehicleVelCmd_DiffDriven c;
  c.lin_vel = v;
  c.ang_vel = w;
  return c;
}
}  // namespace

TEST(BaseAdapter, NavigatorCommandsMoveTheBase) {
  SimBase base;
  FakeClock clock;
  BaseAdapter adapter(base, BaseParams{}, clock.fn());
  auto& robot = adapter.robot();
  for (int i = 0; i < 40; ++i) {  // 4 s at 0.5 m/s, commands every 100 ms
    ASSERT_TRUE(robot.changeSpeeds(cmd(0.5, 0.0)));
    clock.t += 0.1;
    base.advance(0.1, clock.t);
    adapter.tick(clock.t);
  }
  mrpt::math::TPose2D pose, odo;
  mrpt::math::TTwist2D vel;
  mrpt::system::TTimeStamp stamp;
  std::string frame;
  ASSERT_TRUE(robot.getCurrentPoseAndSpeeds(pose, vel, stamp, odo, frame));
  EXPECT_GT(pose.x, 1.5);  // accelerated at 1 m/s^2 to 0.5 m/s, then cruised
  EXPECT_LT(pose.x, 2.0);
  EXPECT_NEAR(vel.vx, 0.5, 1e-6);
  EXPECT_EQ(adapter.counters().watchdog_stops, 0u);
}

TEST(BaseAdapter, WatchdogStopsABaseLeftWithoutCommands) {
  SimBase base;
  FakeClock clock;
  BaseParams p;
  p.watchdog_ms = 300;
  BaseAdapter adapter(base, p, clock.fn());
  ASSERT_TRUE(adapter.command(0.5, 0.1));
  for (int i = 0; i < 20; ++i) {
    clock.t += 0.05;
    base.advance(0.05, clock.t);
    adapter.tick(clock.t);
    if (clock.t < 0.3 - 1e-9) EXPECT_EQ(base.stops(), 0) << clock.t;
  }
  EXPECT_EQ(base.stops(), 1);
  EXPECT_EQ(adapter.counters().watchdog_stops, 1u);
  EXPECT_EQ(base.commandedV(), 0.0);
  // A base standing still is not stopped again.
  clock.t += 5;
  adapter.tick(clock.t);
  EXPECT_EQ(base.stops(), 1);
}

TEST(BaseAdapter, WatchdogThreadHoldsWhenTheCallerStalls) {
  SimBase base;
  BaseParams p;
  p.watchdog_ms = 100;
  const auto t0 = std::chrono::steady_clock::now();
  BaseAdapter adapter(base, p, [t0] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  });
  adapter.startWatchdogThread(10);
  ASSERT_TRUE(adapter.command(0.3, 0));
  // The caller "hangs": only the watchdog thread can stop the base.
  for (int i = 0; i < 200 && base.stops() == 0; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  EXPECT_EQ(base.stops(), 1);
  EXPECT_EQ(adapter.counters().watchdog_stops, 1u);
}

TEST(BaseAdapter, SensorLossIsAnEmergencyStopUntilSensorsReturn) {
  SimBase base;
  FakeClock clock;
  BaseAdapter adapter(base, BaseParams{}, clock.fn());
  ASSERT_TRUE(adapter.command(0.5, 0));
  adapter.setSensorLoss({"LIDAR"}, 1.0);
  EXPECT_TRUE(adapter.emergencyStopped());
  EXPECT_EQ(base.emergencyStops(), 1);
  EXPECT_FALSE(adapter.robot().changeSpeeds(cmd(0.5, 0)));  // refused
  EXPECT_EQ(base.commandedV(), 0.0);
  adapter.setSensorLoss({"LIDAR"}, 1.1);  // still lost: one stop, not one per check
  EXPECT_EQ(adapter.counters().estops, 1u);
  adapter.setSensorLoss({}, 2.0);
  EXPECT_FALSE(adapter.emergencyStopped());
  EXPECT_TRUE(adapter.robot().changeSpeeds(cmd(0.5, 0)));
  EXPECT_EQ(base.commandedV(), 0.5);
  const auto c = adapter.counters();
  EXPECT_EQ(c.refused, 1u);
  EXPECT_EQ(c.releases, 1u);
  ASSERT_EQ(adapter.events().size(), 2u);
  EXPECT_NE(adapter.events()[0].find("emergency stop: lost LIDAR"), std::string::npos);
}

TEST(BaseAdapter, NavigatorStartingItsWatchdogOverridesTheInterval) {
  SimBase base;
  FakeClock clock;
  BaseAdapter adapter(base, BaseParams{}, clock.fn());  // 500 ms
  adapter.robot().startWatchdog(100.f);
  adapter.command(0.2, 0);
  clock.t = 0.15;
  adapter.tick(clock.t);
  EXPECT_EQ(adapter.counters().watchdog_stops, 1u);
}
