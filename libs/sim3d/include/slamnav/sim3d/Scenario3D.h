// A 3D simulation scenario (scenarios/3d-*.ini): world, trajectory and the
// sensors (VLP-16, IMU, GPS, wheel odometry), read strictly: an unknown key
// or section is a ConfigError naming file, [section] and key.
#pragma once

#include <cstdint>
#include <string>

#include "slamnav/config/EffectiveConfig.h"
#include "slamnav/config/Field.h"
#include "slamnav/sim3d/GpsSimulator.h"
#include "slamnav/sim3d/ImuSimulator.h"
#include "slamnav/sim3d/OdometrySimulator.h"
#include "slamnav/sim3d/Trajectory.h"
#include "slamnav/sim3d/Vlp16.h"
#include "slamnav/sim3d/WorldParams.h"

namespace slamnav::config {
class Loader;
}

namespace slamnav::sim3d {

/// The [scenario] section.
struct ScenarioInfoParams {
  std::string description;
  std::uint64_t seed = 1;
  double start_epoch_s = 1700000000;  ///< UNIX time of t = 0 (stamps of every observation)
  double max_duration_s = 0;          ///< 0: the whole trajectory; otherwise stop earlier

  template <class V>
  void visit(V& v) {
    v.field("description", description, "what the scenario is for");
    v.field("seed", seed, "random seed: the same seed gives the same rawlog");
    v.field("start_epoch_s", start_epoch_s, "UNIX time of the first sample", config::between(0, 4e9));
    v.field("max_duration_s", max_duration_s, "simulate at most this long (0: whole trajectory)", config::nonNegative());
  }
  void validate() const {}
};

struct Scenario3D {
  std::string file, name;
  ScenarioInfoParams scenario;
  WorldParams world;
  TrajectoryParams trajectory;
  LidarParams lidar;
  ImuSimParams imu;
  GpsParams gps;
  OdometrySimParams odometry;
  config::EffectiveConfig effective;
};

/// Reads every section of a scenario from `loader` (then loader.finish()).
Scenario3D loadScenario3D(config::Loader& loader);
/// Reads a scenario file strictly; throws common::ConfigError naming file, [section] and key.
Scenario3D loadScenario3D(const std::string& path);
/// True for the file names this loader is for ("3d-*.ini").
bool isScenario3DFile(const std::string& path);

}  // namespace slamnav::sim3d
