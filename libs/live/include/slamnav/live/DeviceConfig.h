// The [device.NAME] sections of a live INI, checked strictly: slamnav's keys
// (LiveParams.h) by the config loader, the driver's keys by letting the MRPT
// driver read them through a recording config — a key neither we nor the
// driver read is an error naming [device.NAME] key, with a "did you mean".
#pragma once

#include <string>
#include <vector>

#include "slamnav/live/LiveParams.h"

namespace slamnav::config {
class Loader;
}

namespace slamnav::live {

struct DeviceConfig {
  std::string section;     ///< "device.LIDAR"
  std::string name;        ///< "LIDAR"
  DeviceParams params;
  std::string driver_ini;  ///< the section for the driver, INI text (sensorLabel defaults to NAME)
  std::vector<std::string> driver_keys;  ///< keys the driver read (validation)
  bool driver_checked = false;           ///< false for drivers unsafe to construct without hardware
};

/// Every [device.*] section: driver constructible, configuration accepted, no
/// unknown key. Throws common::ConfigError naming file:line, [section] and key.
std::vector<DeviceConfig> loadDevices(config::Loader& loader);

/// Register slamnav's own drivers (CSlamnavReplaySensor) in MRPT's sensor
/// factory, so that CGenericSensor::createSensorPtr() finds them (idempotent).
void registerSlamnavDrivers();

/// MRPT's driver classes the Debian build has plus ours (for "did you mean").
const std::vector<std::string>& knownDrivers();

}  // namespace slamnav::live
