// Output files of a 3D run: trajectory.tum (every sweep), keyframes.tum,
// graph.g2o, map.pcd + map.ply (keyframe clouds at their final poses,
// voxel-thinned), scene.3Dscene, map.simplemap (keyframes as point-cloud
// observations at their SE(3) poses) and loop_closures.csv; each atomically.
#pragma once

#include <string>

#include "slamnav/slam3d/Lio3D.h"

namespace slamnav::slam3d {

void writeLio3DOutputs(const std::string& dir, const Lio3D& lio, double map_voxel_m);

}  // namespace slamnav::slam3d
