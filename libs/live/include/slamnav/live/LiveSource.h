// The live device set as an io::RecordSource: the device threads fill the
// Inbox, read() merges their queues in stamp order and hands each observation
// to io::measurementFromObservation (the log readers' adapter), so
// io::MeasurementStream runs over live sensors exactly as over a log.
// Merge rule: the oldest queued observation leaves once every other connected
// device has something queued (its stamp can only be newer) or it has waited
// [live] merge_wait_ms; a device that stopped delivering is not waited for.
#pragma once

#include <functional>
#include <memory>
#include <vector>

#include "slamnav/io/RecordSource.h"
#include "slamnav/live/LiveParams.h"
#include "slamnav/live/SensorThread.h"

namespace slamnav::live {

struct MergeStats {
  std::size_t released = 0;
  double latency_sum_s = 0, latency_max_s = 0;  ///< arrival -> release, host time
  double meanLatency() const { return released ? latency_sum_s / released : 0.0; }
};

class LiveSource : public io::RecordSource {
 public:
  /// Every released observation, in release order (the recorder).
  using Tap = std::function<void(const mrpt::obs::CObservation&)>;

  /// Builds every device (throws common::ConfigError); threads start with start().
  LiveSource(const std::vector<DeviceConfig>& devices, const LiveParams& params, Tap tap = {});
  ~LiveSource() override;

  void start();
  /// Stop the devices; read() then drains what is queued and ends.
  void requestEnd();

  std::optional<std::vector<io::SourceMeasurement>> read(io::StreamReport& report) override;
  double fractionRead() const override { return 0.0; }
  std::string formatName() const override { return "live"; }

  std::vector<DeviceStatus> devices() const;
  /// Observations dropped because a hardware device's queue was full.
  std::size_t queueDrops(std::size_t device) const;
  MergeStats merge() const;
  /// Device index whose data is older than sensor_timeout_ms while it should be delivering.
  std::vector<std::size_t> lostDevices(double host_now_s) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace slamnav::live
