#include "slamnav/slam/MapSession.h"

#include "Slam2DSession.h"
#include "slamnav/common/Error.h"

namespace slamnav::slam {

std::unique_ptr<MapSession> makeMapSession(const MapConfig& cfg, const std::string& out_dir) {
  if (cfg.pipeline.type == "lidar2d") return std::make_unique<Slam2DSession>(cfg, out_dir);
  throw common::ConfigError("", "pipeline", "type", "no pipeline named '" + cfg.pipeline.type + "'");
}

}  // namespace slamnav::slam
