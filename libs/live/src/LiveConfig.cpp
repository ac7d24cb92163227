#include "slamnav/live/LiveConfig.h"

#include <filesystem>

#include "slamnav/common/Error.h"
#include "slamnav/config/Loader.h"

namespace slamnav::live {

LiveConfig loadLiveConfig(config::Loader& loader) {
  LiveConfig c;
  c.source = loader.ini().name();
  c.live = loader.load<LiveParams>("live");
  c.base = loader.load<BaseParams>("base");
  c.robot = loader.load<sim::RobotParams>("robot");
  c.devices = loadDevices(loader);
  if (c.devices.empty())
    throw common::ConfigError(loader.ini().name(), "device.NAME", "",
                              "no device: add a [device.NAME] section with driver = ... (see ini/live-*.ini)");
  c.map = slam::loadMapConfig(loader);
  if (!c.live.navigation_config.empty()) {
    namespace fs = std::filesystem;
    fs::path p(c.live.navigation_config);
    if (p.is_relative()) p = fs::absolute(loader.ini().name()).parent_path() / p;
    c.navigation_path = p.lexically_normal().string();
    if (!fs::is_regular_file(c.navigation_path))
      throw common::ConfigError(loader.ini().name(), "live", "navigation_config",
                                c.navigation_path + " not found (the navigator's INI, e.g. navigate.ini)");
    config::Loader nav(config::IniFile::load(c.navigation_path));
    c.navigation = navigation::loadNavigatorConfig(nav);
    c.navigation_effective = nav.effective();
  }
  return c;
}

config::EffectiveConfig effectiveConfig(const config::Loader& loader, const LiveConfig& cfg) {
  config::EffectiveConfig e = loader.effective();
  for (const auto& sec : cfg.navigation_effective.sections())
    for (const auto& entry : sec.entries) e.set(sec.name, entry.key, entry.value, entry.doc);
  return e;
}

}  // namespace slamnav::live
