// The live status line: per-device rate (from the counts between two
// snapshots), dropped observations, device state when not working, the
// real-time factor (sensor time delivered per wall second), merge latency,
// frames mapped, localization confidence and state, navigation progress and
// the emergency-stop flag. Pure: snapshots in, text out.
#pragma once

#include <string>
#include <vector>

#include "slamnav/live/LiveSource.h"

namespace slamnav::live {

struct LiveSnapshot {
  double wall_s = 0;              ///< since the run started
  double data_span_s = 0;         ///< last minus first delivered stamp
  double data_wall_s = 0;         ///< wall time from the devices' start to the last delivered measurement
  std::size_t frames = 0;
  std::vector<DeviceStatus> devices;
  std::vector<std::size_t> queue_drops;  ///< per device
  std::size_t stream_drops = 0;   ///< dropped by the stream (late, bad stamps)
  MergeStats merge;
  bool estop = false;
  double confidence = -1;         ///< localization confidence in [0, 1]; < 0: not localizing
  std::string localization_state;  ///< tracking / degraded / lost (empty: not localizing)
  std::string navigation;          ///< navigator progress (empty: not navigating)
};

double realTimeFactor(const LiveSnapshot& s);

class StatusLine {
 public:
  std::string update(const LiveSnapshot& s);

 private:
  double last_wall_s_ = 0;
  std::vector<std::size_t> last_counts_;
};

}  // namespace slamnav::live
