// CSlamnavReplaySensor: an MRPT CGenericSensor that plays a log (rawlog, both
// formats, plain/gz, or CARMEN, through libs/io's readers) as if it were a
// device, at real time (speed = 1), N times faster or as fast as it is read
// (speed = max). Registered in MRPT's factory, it runs through exactly the live
// path. Driver keys (besides MRPT's process_rate / sensorLabel):
//   file = LOG                  the log to play
//   speed = 1 | N | max
//   labels = A,B                only these sensor labels (empty: all)
//   restamp = false             true: shift stamps so the first is "now" (a live clock)
//   max_duration_s = 0          play only this much log time (0: all)
// Test features (fault injection), all off by default:
//   fault_disconnect_at_obs = K     after K observations doProcess() throws "disconnected"
//   fault_disconnect_lost_obs = M   observations lost during the outage
//   fault_disconnect_s = T          initialize() fails for T wall seconds after it; at a paced
//                                   speed what fell due meanwhile is lost too
//   fault_clock_jump_at_obs = K     from observation K on, stamps are shifted by
//   fault_clock_jump_s = J          J seconds (negative: the clock goes back)
#pragma once

#include <mrpt/hwdrivers/CGenericSensor.h>

#include <chrono>
#include <deque>
#include <memory>
#include <set>

#include "slamnav/io/RecordSource.h"
#include "slamnav/live/DeviceConfig.h"

namespace slamnav::live {

struct ReplayFaults {
  std::size_t disconnect_at_obs = 0, disconnect_lost_obs = 0, clock_jump_at_obs = 0;
  double disconnect_s = 0, clock_jump_s = 0;
};

class CSlamnavReplaySensor : public mrpt::hwdrivers::CGenericSensor {
  DEFINE_GENERIC_SENSOR(CSlamnavReplaySensor)

 public:
  void initialize() override;
  void doProcess() override;

  /// Seconds of log per second of wall time; 0 = as fast as possible.
  double speed() const { return speed_; }
  bool finished() const { return finished_; }
  std::size_t emitted() const { return emitted_; }
  /// Observations lost to an (injected) outage.
  std::size_t skipped() const { return skipped_; }

 protected:
  void loadConfig_sensorSpecific(const mrpt::config::CConfigFileBase& cfg, const std::string& section) override;

 private:
  using Clock = std::chrono::steady_clock;
  bool fillAhead();
  void emit(io::SourceMeasurement sm);

  std::string file_;
  double speed_ = 1.0, max_duration_s_ = 0;
  bool restamp_ = false;
  std::set<std::string> labels_;
  ReplayFaults faults_;

  std::unique_ptr<io::RecordSource> source_;
  io::StreamReport scratch_;
  std::deque<io::SourceMeasurement> ahead_;
  bool started_ = false, finished_ = false, disconnected_ = false, fault_done_ = false, catching_up_ = false;
  double first_stamp_s_ = 0, restamp_offset_s_ = 0;
  Clock::time_point start_, down_until_;
  std::size_t emitted_ = 0, skipped_ = 0;
};

}  // namespace slamnav::live
