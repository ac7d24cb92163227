// Everything map building reads from the INI file, in one call:
// [grid_map], [point_map] and [map_output].
#pragma once

#include "slamnav/config/Loader.h"
#include "slamnav/mapping/GridMapParams.h"
#include "slamnav/mapping/MapOutputs.h"
#include "slamnav/mapping/PointMapParams.h"

namespace slamnav::mapping {

struct MappingConfig {
  GridMapParams grid;
  PointMapParams points;
  MapOutputParams output;
};

inline MappingConfig loadMappingConfig(config::Loader& loader) {
  return {loader.load<GridMapParams>("grid_map"), loader.load<PointMapParams>("point_map"),
          loader.load<MapOutputParams>("map_output")};
}

}  // namespace slamnav::mapping
