// One MRPT CGenericSensor driven in its own thread, rawlog-grabber style:
// createSensorPtr(driver), loadConfig(section), initialize() (retried with
// exponential backoff), then doProcess() at the driver's process_rate and
// getObservations() into the Inbox after the device's clock check. A driver
// exception or error state is a disconnect: reported, counted and retried
// while the other devices keep going.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "slamnav/live/ClockGuard.h"
#include "slamnav/live/DeviceConfig.h"
#include "slamnav/live/Inbox.h"

namespace slamnav::live {

enum class DeviceState { Starting, Working, Retrying, Failed, Finished };
const char* toString(DeviceState s);

struct DeviceEvent {
  double host_s = 0;
  std::string what;
};

/// A consistent copy of a device's counters.
struct DeviceStatus {
  std::string name, driver;
  DeviceState state = DeviceState::Starting;
  std::size_t observations = 0;   ///< handed to the inbox
  std::size_t failures = 0;       ///< initialize()/doProcess() exceptions and error states
  std::size_t disconnects = 0;    ///< working -> retrying transitions
  std::size_t reconnects = 0;     ///< retrying -> working after a disconnect
  std::size_t clock_jumps = 0;
  double last_data_host_s = -1;   ///< host time of the last observation (-1: none yet)
  double first_stamp_s = -1, last_stamp_s = -1;
  double clock_offset_s = 0;      ///< host minus device clock at the last observation
  std::string last_error;
  std::vector<DeviceEvent> events;
};

class SensorThread {
 public:
  /// Creates and configures the driver (throws common::ConfigError); the thread starts with start().
  SensorThread(const DeviceConfig& cfg, std::size_t index, Inbox& inbox, const ClockGuardParams& clock);
  ~SensorThread();
  SensorThread(const SensorThread&) = delete;
  SensorThread& operator=(const SensorThread&) = delete;

  void start();
  /// Ask the thread to end and wait for it.
  void stop();
  DeviceStatus status() const;
  const DeviceConfig& config() const;
  /// True for replay devices (they wait for room instead of dropping).
  bool isReplay() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Seconds on the host's monotonic clock (the one every host_s uses).
double hostNow();

}  // namespace slamnav::live
