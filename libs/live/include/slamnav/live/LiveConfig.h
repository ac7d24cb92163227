// Everything `slamnav live` reads from its INI: [live], [base], [robot], the
// [device.NAME] driver sections, and every section `slamnav map` reads (the
// pipeline, ingestion with its [sensor.LABEL] overrides, the SLAM and mapping
// sections), strictly: a live INI is a slam INI plus the live sections.
// [live] navigation_config names the INI of the navigator and localizer
// sections (slamnav navigate's, loaded strictly with its own loader), used
// by localization (--map) and navigation (--goal).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "slamnav/config/EffectiveConfig.h"
#include "slamnav/live/BaseAdapter.h"
#include "slamnav/live/DeviceConfig.h"
#include "slamnav/live/LiveParams.h"
#include "slamnav/navigation/NavigatorParams.h"
#include "slamnav/sim/Simulator.h"
#include "slamnav/slam/MapConfig.h"

namespace slamnav::live {

struct LiveConfig {
  std::string source;  ///< the INI file
  LiveParams live;
  BaseParams base;
  sim::RobotParams robot;  ///< [robot]: footprint and motion limits (navigator, simulated base)
  std::vector<DeviceConfig> devices;
  slam::MapConfig map;
  std::optional<navigation::NavigatorConfig> navigation;  ///< from [live] navigation_config
  std::string navigation_path;                            ///< that file, resolved
  config::EffectiveConfig navigation_effective;           ///< its effective sections
};

/// Loads every section and calls loader.finish(); at least one [device.NAME].
/// Throws common::ConfigError naming [live] navigation_config when that file is missing.
LiveConfig loadLiveConfig(config::Loader& loader);

/// The run's effective configuration: the live INI's plus the navigation file's sections.
config::EffectiveConfig effectiveConfig(const config::Loader& loader, const LiveConfig& cfg);

}  // namespace slamnav::live
