// slam::loadMapConfig and slam::makeMapSession: the one place that sees both
// pipelines ([pipeline] type = lidar2d | lio3d).
#include "Lio3DSession.h"
#include "slamnav/common/Error.h"
#include "slamnav/config/Loader.h"
#include "slamnav/slam/MapConfig.h"
#include "slamnav/slam/MapSession.h"
#include "slamnav/slam3d/Lio3DConfig.h"

namespace slamnav::slam {

MapConfig loadMapConfig(config::Loader& loader) {
  MapConfig c;
  c.pipeline = loader.load<PipelineParams>("pipeline");
  c.ingest = io::loadIngestParams(loader);
  if (c.pipeline.type == "lio3d")
    c.lio3d = std::make_shared<const slam3d::Lio3DConfig>(slam3d::loadLio3DConfig(loader));
  else
    loadLidar2DSections(loader, c);
  loader.finish();
  return c;
}

std::unique_ptr<MapSession> makeMapSession(const MapConfig& cfg, const std::string& out_dir) {
  if (cfg.pipeline.type == "lidar2d") return makeLidar2DSession(cfg, out_dir);
  if (cfg.pipeline.type == "lio3d" && cfg.lio3d)
    return std::make_unique<slam3d::Lio3DSession>(*cfg.lio3d, cfg.ingest, out_dir);
  throw common::ConfigError("", "pipeline", "type", "no pipeline named '" + cfg.pipeline.type + "'");
}

}  // namespace slamnav::slam
