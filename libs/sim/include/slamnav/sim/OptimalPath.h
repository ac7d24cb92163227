// Reference path lengths for the benchmark: an exact Euclidean distance
// transform of the map's obstacles, the map inflated by the robot radius, and
// an exact 8-connected grid Dijkstra over it (the "optimal length").
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

namespace slamnav::sim {

class WorldMap;

/// Distance (m) from each cell centre to the nearest non-free cell centre
/// (unknown counts as an obstacle); row-major, sizeX() per row.
/// Felzenszwalb & Huttenlocher, "Distance Transforms of Sampled Functions", 2012.
std::vector<float> obstacleDistance(const WorldMap& world);

struct OptimalPath {
  double length_m = 0;                 ///< of the taut path (grid path with line-of-sight shortcuts)
  double grid_length_m = 0;            ///< of the 8-connected grid path itself
  std::vector<Eigen::Vector2d> cells;  ///< taut path vertices from start to goal
};

/// Shortest 8-connected path between the cells of `from` and `to` through
/// cells at least `radius_m` from obstacles (cell boundaries, i.e. distance
/// minus half a cell), then pulled taut by greedy line-of-sight shortcuts
/// through the same free cells (removes the 8-connected metric's up-to-8%
/// excess); nothing when either end is blocked or no path exists.
/// snap_start_m > 0: a start off the passable cells (a robot close to a wall
/// when an event happens) starts from the nearest passable cell within this
/// distance instead, the straight step to it counted in the length.
std::optional<OptimalPath> shortestGridPath(const WorldMap& world, const std::vector<float>& distance, double radius_m,
                                            const Eigen::Vector2d& from, const Eigen::Vector2d& to,
                                            double snap_start_m = 0.0);

}  // namespace slamnav::sim
