#include "slamnav/slam/MapConfig.h"

#include "slamnav/config/Loader.h"

namespace slamnav::slam {

void loadLidar2DSections(config::Loader& loader, MapConfig& c) {
  c.slam2d = loadSlam2DConfig(loader);
  c.mapping = mapping::loadMappingConfig(loader);
}

}  // namespace slamnav::slam
