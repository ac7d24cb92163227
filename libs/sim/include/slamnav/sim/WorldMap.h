// The static world of a simulation: an MRPT occupancy grid loaded from a ROS
// map_server map (PNG + YAML) or a serialised .gridmap(.gz), plus the queries
// the simulator needs (occupied cells near a point).
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

namespace mrpt::maps {
class COccupancyGridMap2D;
}

namespace slamnav::sim {

class WorldMap {
 public:
  /// Cells whose free probability is below this are obstacles for collisions.
  static constexpr float kOccupiedBelow = 0.5f;
  /// Cells whose free probability is at most this block rays and planning (unknown included).
  static constexpr float kFreeAbove = 0.6f;

  /// Load `path` (*.yaml in ROS map_server format, or *.gridmap / *.gridmap.gz);
  /// throws common::InputError naming the file (and YAML key) on bad input.
  static WorldMap load(const std::string& path);
  explicit WorldMap(std::shared_ptr<const mrpt::maps::COccupancyGridMap2D> grid);

  const mrpt::maps::COccupancyGridMap2D& grid() const { return *grid_; }
  std::shared_ptr<const mrpt::maps::COccupancyGridMap2D> gridPtr() const { return grid_; }

  double resolution() const;
  int sizeX() const;
  int sizeY() const;
  Eigen::Vector2d cellCenter(int cx, int cy) const;
  bool isOccupied(int cx, int cy) const;  ///< outside the grid counts as occupied
  bool isFree(int cx, int cy) const;      ///< clearly free (> kFreeAbove)
  /// Centres of occupied cells within `radius_m` of `p` (cells outside the grid excluded).
  std::vector<Eigen::Vector2d> occupiedNear(const Eigen::Vector2d& p, double radius_m) const;

 private:
  std::shared_ptr<const mrpt::maps::COccupancyGridMap2D> grid_;
};

}  // namespace slamnav::sim
