#include "slamnav/mapping/SceneFile.h"

#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/maps/CSimplePointsMap.h>
#include <mrpt/opengl/COpenGLScene.h>
#include <mrpt/opengl/CSetOfLines.h>
#include <mrpt/opengl/CSetOfObjects.h>

#include "GzFile.h"
#include "slamnav/common/Error.h"

namespace slamnav::mapping {

void writeScene(const std::string& path, const mrpt::maps::COccupancyGridMap2D* grid,
                const mrpt::maps::CSimplePointsMap* points, const std::vector<common::Pose2>& trajectory) {
  mrpt::opengl::COpenGLScene scene;
  if (grid) {
    auto obj = mrpt::opengl::CSetOfObjects::Create();
    grid->getVisualizationInto(*obj);
    obj->setName("grid_map");
    scene.insert(obj);
  }
  if (points) {
    auto obj = mrpt::opengl::CSetOfObjects::Create();
    points->getVisualizationInto(*obj);
    obj->setName("point_map");
    obj->setLocation(0, 0, 0.01);  // just above the grid
    scene.insert(obj);
  }
  if (trajectory.size() >= 2) {
    auto line = mrpt::opengl::CSetOfLines::Create();
    for (std::size_t i = 1; i < trajectory.size(); ++i)
      line->appendLine(trajectory[i - 1].x, trajectory[i - 1].y, 0.05, trajectory[i].x, trajectory[i].y, 0.05);
    line->setColor_u8(0xff, 0x20, 0x20);
    line->setLineWidth(2);
    line->setName("trajectory");
    scene.insert(line);
  }
  detail::writeSerializedGz(path, scene);  // what COpenGLScene::saveToFile writes, RLE-compressed
}

}  // namespace slamnav::mapping
