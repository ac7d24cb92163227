// Everything `slamnav map` reads from its INI: the pipeline choice, the
// ingestion sections and the pipeline's own sections, strictly.
#pragma once

#include "slamnav/io/IngestParams.h"
#include "slamnav/mapping/MappingConfig.h"
#include "slamnav/slam/PipelineParams.h"
#include "slamnav/slam/Slam2DConfig.h"

namespace slamnav::slam {

struct MapConfig {
  PipelineParams pipeline;
  io::IngestParams ingest;
  Slam2DConfig slam2d;
  mapping::MappingConfig mapping;
};

/// Loads every section and calls loader.finish() (unknown sections are errors).
MapConfig loadMapConfig(config::Loader& loader);

}  // namespace slamnav::slam
