// Everything `slamnav live` reads from its INI: [live], [base], the
// [device.NAME] driver sections, and every section `slamnav map` reads (the
// pipeline, ingestion with its [sensor.LABEL] overrides, the SLAM and mapping
// sections), strictly: a live INI is a slam INI plus the live sections.
#pragma once

#include <vector>

#include "slamnav/live/BaseAdapter.h"
#include "slamnav/live/DeviceConfig.h"
#include "slamnav/live/LiveParams.h"
#include "slamnav/slam/MapConfig.h"

namespace slamnav::live {

struct LiveConfig {
  LiveParams live;
  BaseParams base;
  std::vector<DeviceConfig> devices;
  slam::MapConfig map;
};

/// Loads every section and calls loader.finish(); at least one [device.NAME].
LiveConfig loadLiveConfig(config::Loader& loader);

}  // namespace slamnav::live
