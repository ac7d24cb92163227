// Everything `slamnav map` reads from its INI: the pipeline choice, the
// ingestion sections and the chosen pipeline's own sections, strictly (the
// sections of the other pipeline are unknown sections, hence errors).
//
// loadMapConfig and makeMapSession are defined in libs/slam3d (MapFactory.cpp),
// the one library that sees both pipelines; link slamnav::slam3d to use them.
#pragma once

#include <memory>

#include "slamnav/io/IngestParams.h"
#include "slamnav/mapping/MappingConfig.h"
#include "slamnav/slam/PipelineParams.h"
#include "slamnav/slam/Slam2DConfig.h"

namespace slamnav::slam3d {
struct Lio3DConfig;
}

namespace slamnav::slam {

struct MapConfig {
  PipelineParams pipeline;
  io::IngestParams ingest;
  Slam2DConfig slam2d;              ///< type = lidar2d
  mapping::MappingConfig mapping;   ///< type = lidar2d
  std::shared_ptr<const slam3d::Lio3DConfig> lio3d;  ///< type = lio3d
};

/// Loads every section and calls loader.finish() (unknown sections are errors).
MapConfig loadMapConfig(config::Loader& loader);

/// The 2D pipeline's own sections ([preprocess] ... and the mapping ones) into cfg.
void loadLidar2DSections(config::Loader& loader, MapConfig& cfg);

}  // namespace slamnav::slam
