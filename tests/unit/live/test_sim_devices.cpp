// slamnav's simulated devices through MRPT's sensor factory: the lidar
// ray-casts the world from the simulated base's true pose, the odometry
// follows the base (exactly without noise), both need a published base, and
// the lidar's injected silence holds.
#include <gtest/gtest.h>
#include <mrpt/config/CConfigFileMemory.h>
#include <mrpt/hwdrivers/CGenericSensor.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CObservationOdometry.h>

#include <chrono>
#include <cmath>
#include <thread>

#include "slamnav/live/DeviceConfig.h"
#include "slamnav/live/SensorThread.h"
#include "slamnav/live/SimBase.h"

using namespace slamnav;
using namespace slamnav::live;

namespace {
mrpt::hwdrivers::CGenericSensor::Ptr make(const std::string& driver, const std::string& keys) {
  registerSlamnavDrivers();
  auto s = mrpt::hwdrivers::CGenericSensor::createSensorPtr(driver);
  EXPECT_TRUE(s);
  mrpt::config::CConfigFileMemory cfg("[dev]\nsensorLabel = DEV\n" + keys);
  s->loadConfig(cfg, "dev");
  return s;
}
template <class T>
std::vector<std::shared_ptr<T>> observations(mrpt::hwdrivers::CGenericSensor& s) {
  std::vector<std::shared_ptr<T>> v;
  for (auto& [t, o] : s.getObservations())
    if (auto x = std::dynamic_pointer_cast<T>(o)) v.push_back(x);
  return v;
}
const std::string kWorld = std::string("world = ") + SLAMNAV_SOURCE_DIR + "/maps/worlds/office.yaml\n";
}  // namespace

TEST(SimDevices, LidarSeesTheWallFromTheBasePose) {
  // Office world: the room around (3, 4) has its east wall at x = 6 m.
  auto base = std::make_shared<SimBase>(sim::DiffDriveLimits{}, common::Pose2(3, 4, 0));
  registerSimBase("base", base);
  auto lidar = make("CSlamnavSimLidar", kWorld + "beams = 181\nfov_deg = 180\nrange_noise_std_m = 0\n");
  lidar->initialize();
  lidar->doProcess();
  const auto scans = observations<mrpt::obs::CObservation2DRangeScan>(*lidar);
  ASSERT_EQ(scans.size(), 1u);
  ASSERT_EQ(scans[0]->getScanSize(), 181u);
  EXPECT_EQ(scans[0]->sensorLabel, "DEV");
  ASSERT_TRUE(scans[0]->getScanRangeValidity(90));
  EXPECT_NEAR(scans[0]->getScanRange(90), 3.0, 0.1);  // straight ahead
  const double stamp = mrpt::Clock::toDouble(scans[0]->timestamp);
  EXPECT_NEAR(stamp, mrpt::Clock::nowDouble(), 1.0);  // a live clock
  unregisterSimBase("base");
}

TEST(SimDevices, OdometryFollowsTheBaseAndLidarNeedsABase) {
  auto base = std::make_shared<SimBase>(sim::DiffDriveLimits{}, common::Pose2(1, 2, 0));
  registerSimBase("base", base);
  auto odo = make("CSlamnavSimOdometry", "xy_std_per_m = 0\nyaw_std_deg_per_m = 0\nyaw_std_per_rad = 0\n");
  odo->initialize();
  base->setVelocity(0.5, 0.0);
  for (int i = 0; i < 10; ++i) {
    odo->doProcess();
    std::this_thread::sleep_for(std::chrono::milliseconds(30));
  }
  odo->doProcess();
  const auto o = observations<mrpt::obs::CObservationOdometry>(*odo);
  ASSERT_EQ(o.size(), 11u);
  const auto truth = base->truthAt(hostNow());
  EXPECT_GT(o.back()->odometry.x(), 1.02);  // moved
  EXPECT_NEAR(o.back()->odometry.x(), truth.T_world_base.x, 0.05);
  EXPECT_NEAR(o.back()->odometry.y(), 2.0, 1e-9);
  EXPECT_TRUE(o.back()->hasVelocities);
  unregisterSimBase("base");
  auto lidar = make("CSlamnavSimLidar", kWorld);
  EXPECT_THROW(lidar->initialize(), std::exception);  // nothing to ride on
}

TEST(SimDevices, SilentLidarAndBadKeysAreRejected) {
  auto base = std::make_shared<SimBase>(sim::DiffDriveLimits{}, common::Pose2(3, 4, 0));
  registerSimBase("base", base);
  auto lidar = make("CSlamnavSimLidar", kWorld + "fault_silent_after_s = 0.05\n");
  lidar->initialize();
  lidar->doProcess();
  EXPECT_EQ(observations<mrpt::obs::CObservation2DRangeScan>(*lidar).size(), 1u);
  std::this_thread::sleep_for(std::chrono::milliseconds(80));
  lidar->doProcess();
  EXPECT_TRUE(observations<mrpt::obs::CObservation2DRangeScan>(*lidar).empty());
  unregisterSimBase("base");
  EXPECT_ANY_THROW(make("CSlamnavSimLidar", kWorld + "beams = 1\n"));
  EXPECT_ANY_THROW(make("CSlamnavSimLidar", "world = /nonexistent.yaml\n"));
  EXPECT_ANY_THROW(make("CSlamnavSimOdometry", "xy_std_per_m = -1\n"));
}
