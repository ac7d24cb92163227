// Point map as ASCII PLY (SceneViewer3D, MeshLab, CloudCompare, PCL) and as
// plain "x y z" text.
#pragma once

#include <string>

namespace mrpt::maps {
class CSimplePointsMap;
}

namespace slamnav::mapping {

void writePointCloudPly(const std::string& path, const mrpt::maps::CSimplePointsMap& points);
void writePointCloudText(const std::string& path, const mrpt::maps::CSimplePointsMap& points);

}  // namespace slamnav::mapping
