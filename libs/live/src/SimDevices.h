// slamnav's simulated devices, MRPT CGenericSensor drivers registered in
// MRPT's sensor factory like CSlamnavReplaySensor, so `slamnav live` runs a
// closed loop without hardware through exactly the live path. Both ride on a
// simulated base published by the live run (registerSimBase, SimBase.h) and
// stamp their observations with the wall clock.
//
// CSlamnavSimLidar: a 2D lidar ray-cast from the base's true pose through a
// world map (libs/sim's Lidar on a sim::WorldMap). Driver keys (besides MRPT's
// process_rate = scan rate in Hz, sensorLabel):
//   world = FILE            ROS map_server YAML or .gridmap(.gz); relative to the INI's folder
//   base = base             the simulated base it rides on ([base] type = sim publishes "base")
//   beams, fov_deg, max_range_m, range_noise_std_m, mount_x_m, mount_z_m, seed   (sim::LidarParams)
//   fault_silent_after_s = 0  test feature: no scan after this much wall time (0 = never)
//
// CSlamnavSimOdometry: the base's wheel odometry (CObservationOdometry with
// velocities): the true increments plus zero-mean noise growing with distance
// and angle, integrated. Keys: base, xy_std_per_m, yaw_std_deg_per_m,
// yaw_std_per_rad, seed, fault_silent_after_s.
#pragma once

#include <mrpt/hwdrivers/CGenericSensor.h>

#include <chrono>
#include <memory>
#include <random>

#include "slamnav/common/Pose2.h"
#include "slamnav/sim/Lidar.h"
#include "slamnav/sim/WorldMap.h"

namespace slamnav::live {

class SimBase;

class CSlamnavSimLidar : public mrpt::hwdrivers::CGenericSensor {
  DEFINE_GENERIC_SENSOR(CSlamnavSimLidar)

 public:
  void initialize() override;
  void doProcess() override;

 protected:
  void loadConfig_sensorSpecific(const mrpt::config::CConfigFileBase& cfg, const std::string& section) override;

 private:
  std::string base_name_ = "base";
  std::shared_ptr<sim::WorldMap> world_;
  sim::LidarParams params_;
  std::unique_ptr<sim::Lidar> lidar_;
  std::shared_ptr<SimBase> base_;
  double silent_after_s_ = 0;
  std::chrono::steady_clock::time_point start_;
};

class CSlamnavSimOdometry : public mrpt::hwdrivers::CGenericSensor {
  DEFINE_GENERIC_SENSOR(CSlamnavSimOdometry)

 public:
  void initialize() override;
  void doProcess() override;

 protected:
  void loadConfig_sensorSpecific(const mrpt::config::CConfigFileBase& cfg, const std::string& section) override;

 private:
  std::string base_name_ = "base";
  double xy_std_per_m_ = 0.01, yaw_std_deg_per_m_ = 0.5, yaw_std_per_rad_ = 0.01;
  std::uint32_t seed_ = 1;
  std::mt19937 rng_;
  std::shared_ptr<SimBase> base_;
  bool have_last_ = false;
  common::Pose2 T_world_last_, T_odom_;
  double silent_after_s_ = 0;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace slamnav::live
