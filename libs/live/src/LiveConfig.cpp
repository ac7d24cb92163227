#include "slamnav/live/LiveConfig.h"

#include "slamnav/config/Loader.h"

namespace slamnav::live {

LiveConfig loadLiveConfig(config::Loader& loader) {
  LiveConfig c;
  c.live = loader.load<LiveParams>("live");
  c.base = loader.load<BaseParams>("base");
  c.devices = loadDevices(loader);
  if (c.devices.empty())
    throw common::ConfigError(loader.ini().name(), "device.NAME", "",
                              "no device: add a [device.NAME] section with driver = ... (see ini/live-*.ini)");
  c.map = slam::loadMapConfig(loader);
  return c;
}

}  // namespace slamnav::live
