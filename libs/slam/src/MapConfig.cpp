#include "slamnav/slam/MapConfig.h"

#include "slamnav/config/Loader.h"

namespace slamnav::slam {

MapConfig loadMapConfig(config::Loader& loader) {
  MapConfig c;
  c.pipeline = loader.load<PipelineParams>("pipeline");
  c.ingest = io::loadIngestParams(loader);
  c.slam2d = loadSlam2DConfig(loader);
  c.mapping = mapping::loadMappingConfig(loader);
  loader.finish();
  return c;
}

}  // namespace slamnav::slam
