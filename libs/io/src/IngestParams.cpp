#include "slamnav/io/IngestParams.h"

#include "slamnav/config/Loader.h"

namespace slamnav::io {

void CarmenParams::validate() const {
  if (min_range_m > 0 && max_range_m > 0 && min_range_m >= max_range_m)
    throw config::InvalidParam("min_range_m", "must be below max_range_m");
}

SensorParams IngestParams::forLabel(const std::string& label) const {
  const auto it = sensors.find(label);
  if (it != sensors.end()) return it->second;
  SensorParams p;
  p.stamp_policy = input.stamp_policy;
  p.max_gap_s = input.max_gap_s;
  return p;
}

IngestParams loadIngestParams(config::Loader& loader) {
  IngestParams p;
  p.input = loader.load<InputParams>("input");
  p.carmen = loader.load<CarmenParams>("carmen");
  const std::string prefix = "sensor.";
  for (const auto& section : loader.sectionsWithPrefix(prefix)) {
    const std::string label = section.substr(prefix.size());
    if (label.empty())
      throw common::ConfigError(loader.ini().name(), section, "", "section needs a sensor label: [sensor.LABEL]");
    p.sensors[label] = loader.load<SensorParams>(section, p.forLabel(label));
  }
  return p;
}

}  // namespace slamnav::io
