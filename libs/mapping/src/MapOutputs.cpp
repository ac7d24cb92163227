#include "slamnav/mapping/MapOutputs.h"

#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/maps/CSimplePointsMap.h>

#include "slamnav/common/AtomicFile.h"
#include "slamnav/mapping/GridMapBuilder.h"
#include "slamnav/mapping/GridMapFile.h"
#include "slamnav/mapping/PointCloudFile.h"
#include "slamnav/mapping/PointMapBuilder.h"
#include "slamnav/mapping/RosMapFile.h"
#include "slamnav/mapping/SceneFile.h"
#include "slamnav/mapping/SimpleMapFile.h"

namespace slamnav::mapping {

MapProducts buildMaps(const std::vector<PosedScan>& scans, const GridMapParams& grid_params,
                      const PointMapParams& point_params) {
  return {buildGridMap(scans, grid_params), buildPointMap(scans, point_params)};
}

std::vector<std::string> writeMapOutputs(const std::string& dir, const std::vector<PosedScan>& scans,
                                         const MapProducts& maps, const MapOutputParams& params) {
  common::ensureDirectory(dir);
  std::vector<std::string> written;
  const std::string base = dir + "/";
  if (maps.grid && params.write_gridmap) {
    writeGridMapFile(base + "map.gridmap.gz", *maps.grid);
    written.push_back(base + "map.gridmap.gz");
  }
  if (maps.grid && params.write_ros_map) {
    written.push_back(writeRosMap(base + "map.yaml", *maps.grid, {params.occupied_thresh, params.free_thresh}));
    written.push_back(base + "map.yaml");
  }
  if (params.write_simplemap) {
    writeSimpleMap(base + "map.simplemap", scans);
    written.push_back(base + "map.simplemap");
  }
  if (params.write_scene) {
    std::vector<common::Pose2> trajectory;
    for (const auto& s : scans) trajectory.push_back(s.T_map_base);
    writeScene(base + "scene.3Dscene", maps.grid.get(), maps.points.get(), trajectory);
    written.push_back(base + "scene.3Dscene");
  }
  if (maps.points && params.write_points_ply) {
    writePointCloudPly(base + "map_points.ply", *maps.points);
    written.push_back(base + "map_points.ply");
  }
  if (maps.points && params.write_points_text) {
    writePointCloudText(base + "map_points.txt", *maps.points);
    written.push_back(base + "map_points.txt");
  }
  return written;
}

}  // namespace slamnav::mapping
