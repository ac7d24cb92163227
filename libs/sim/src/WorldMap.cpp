#include "slamnav/sim/WorldMap.h"

#include <mrpt/maps/COccupancyGridMap2D.h>

#include "RosMapReader.h"

namespace slamnav::sim {

WorldMap WorldMap::load(const std::string& path) {
  return WorldMap(std::make_shared<const mrpt::maps::COccupancyGridMap2D>(readGridFile(path)));
}

WorldMap::WorldMap(std::shared_ptr<const mrpt::maps::COccupancyGridMap2D> grid) : grid_(std::move(grid)) {}

double WorldMap::resolution() const { return grid_->getResolution(); }
int WorldMap::sizeX() const { return static_cast<int>(grid_->getSizeX()); }
int WorldMap::sizeY() const { return static_cast<int>(grid_->getSizeY()); }

Eigen::Vector2d WorldMap::cellCenter(int cx, int cy) const { return {grid_->idx2x(cx), grid_->idx2y(cy)}; }

bool WorldMap::isOccupied(int cx, int cy) const {
  if (cx < 0 || cy < 0 || cx >= sizeX() || cy >= sizeY()) return true;
  return grid_->getCell(cx, cy) < kOccupiedBelow;
}

bool WorldMap::isFree(int cx, int cy) const {
  if (cx < 0 || cy < 0 || cx >= sizeX() || cy >= sizeY()) return false;
  return grid_->getCell(cx, cy) > kFreeAbove;
}

std::vector<Eigen::Vector2d> WorldMap::occupiedNear(const Eigen::Vector2d& p, double radius_m) const {
  std::vector<Eigen::Vector2d> out;
  const int x0 = std::max(0, grid_->x2idx(p.x() - radius_m)), x1 = std::min(sizeX() - 1, grid_->x2idx(p.x() + radius_m));
  const int y0 = std::max(0, grid_->y2idx(p.y() - radius_m)), y1 = std::min(sizeY() - 1, grid_->y2idx(p.y() + radius_m));
  const double r2 = radius_m * radius_m;
  for (int cy = y0; cy <= y1; ++cy)
    for (int cx = x0; cx <= x1; ++cx) {
      if (grid_->getCell(cx, cy) >= kOccupiedBelow) continue;
      const Eigen::Vector2d c = cellCenter(cx, cy);
      if ((c - p).squaredNorm() <= r2) out.push_back(c);
    }
  return out;
}

}  // namespace slamnav::sim
