// The map products of a run and the files they are written to, INI section
// [map_output]. Names inside the output folder are fixed:
//   map.gridmap.gz, map.yaml + map.png, map.simplemap, scene.3Dscene,
//   map_points.ply, map_points.txt
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "slamnav/config/Field.h"
#include "slamnav/mapping/GridMapParams.h"
#include "slamnav/mapping/PointMapParams.h"
#include "slamnav/mapping/PosedScan.h"

namespace mrpt::maps {
class COccupancyGridMap2D;
class CSimplePointsMap;
}  // namespace mrpt::maps

namespace slamnav::mapping {

struct MapOutputParams {
  bool write_gridmap = true, write_ros_map = true, write_simplemap = true, write_scene = true;
  bool write_points_ply = true, write_points_text = false;
  double occupied_thresh = 0.65, free_thresh = 0.196;

  template <class V>
  void visit(V& v) {
    v.field("write_gridmap", write_gridmap, "map.gridmap.gz (MRPT)");
    v.field("write_ros_map", write_ros_map, "map.yaml + map.png (ROS map_server)");
    v.field("write_simplemap", write_simplemap, "map.simplemap (keyframes + scans)");
    v.field("write_scene", write_scene, "scene.3Dscene (SceneViewer3D)");
    v.field("write_points_ply", write_points_ply, "map_points.ply");
    v.field("write_points_text", write_points_text, "map_points.txt (x y z)");
    v.field("occupied_thresh", occupied_thresh, "p(occupied) above: occupied pixel", config::between(0, 1));
    v.field("free_thresh", free_thresh, "p(occupied) below: free pixel", config::between(0, 1));
  }
  void validate() const {
    if (!(free_thresh < occupied_thresh)) throw config::InvalidParam("free_thresh", "must be below occupied_thresh");
  }
};

struct MapProducts {
  std::shared_ptr<mrpt::maps::COccupancyGridMap2D> grid;
  std::shared_ptr<mrpt::maps::CSimplePointsMap> points;
};

MapProducts buildMaps(const std::vector<PosedScan>& scans, const GridMapParams& grid_params,
                      const PointMapParams& point_params);

/// Writes the enabled files into `dir` (created if needed); returns their paths.
std::vector<std::string> writeMapOutputs(const std::string& dir, const std::vector<PosedScan>& scans,
                                         const MapProducts& maps, const MapOutputParams& params);

}  // namespace slamnav::mapping
