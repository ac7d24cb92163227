// path.png of a run: the map, the inflated-free reference path, the driven
// ground-truth path, the pose the navigator believed, obstacles, goals and
// collision spots.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "slamnav/sim/Shape2.h"

namespace slamnav::sim {

class WorldMap;

struct PathDrawing {
  std::vector<Eigen::Vector2d> reference, driven, believed, collisions, goals;
  std::vector<Shape2> obstacles;  ///< drawn as outlines (e.g. a few instants per obstacle)
};

/// Write the drawing atomically as PNG; throws common::Error on failure.
void writePathImage(const std::string& path, const WorldMap& world, const PathDrawing& drawing);

}  // namespace slamnav::sim
