#include "slamnav/live/StatusLine.h"

#include <cstdio>

#include "slamnav/common/Progress.h"

namespace slamnav::live {

double realTimeFactor(const LiveSnapshot& s) { return s.data_wall_s > 0 ? s.data_span_s / s.data_wall_s : 0.0; }

std::string StatusLine::update(const LiveSnapshot& s) {
  const double dt = s.wall_s - last_wall_s_;
  last_counts_.resize(s.devices.size(), 0);
  std::string line = "live " + common::formatDuration(s.wall_s);
  char buf[160];
  std::size_t drops = s.stream_drops;
  for (std::size_t i = 0; i < s.devices.size(); ++i) {
    const DeviceStatus& d = s.devices[i];
    const double rate = dt > 0 ? (d.observations - last_counts_[i]) / dt : 0.0;
    std::snprintf(buf, sizeof buf, "  %s %.1f Hz", d.name.c_str(), rate);
    line += buf;
    if (d.state != DeviceState::Working) line += std::string(" (") + toString(d.state) + ")";
    if (d.clock_jumps) line += " jumps " + std::to_string(d.clock_jumps);
    drops += i < s.queue_drops.size() ? s.queue_drops[i] : 0;
    last_counts_[i] = d.observations;
  }
  std::snprintf(buf, sizeof buf, "  dropped %zu  rtf %.2fx  lat %.0f ms  frames %zu", drops, realTimeFactor(s),
                s.merge.meanLatency() * 1e3, s.frames);
  line += buf;
  if (s.confidence >= 0) {
    std::snprintf(buf, sizeof buf, "  conf %.2f", s.confidence);
    line += buf;
  }
  if (!s.localization_state.empty()) line += " " + s.localization_state;
  if (!s.navigation.empty()) line += "  " + s.navigation;
  if (s.estop) line += "  E-STOP";
  last_wall_s_ = s.wall_s;
  return line;
}

}  // namespace slamnav::live
