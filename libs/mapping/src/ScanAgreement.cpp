#include "slamnav/mapping/ScanAgreement.h"

#include <cmath>
#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/obs/CObservation2DRangeScan.h>

#include "MrptConversions.h"

namespace slamnav::mapping {

namespace {
using mrpt::maps::COccupancyGridMap2D;

bool occupiedNear(const COccupancyGridMap2D& g, const Eigen::Vector2d& p) {
  const int cx = g.x2idx(p.x()), cy = g.y2idx(p.y());
  for (int dx = -1; dx <= 1; ++dx)
    for (int dy = -1; dy <= 1; ++dy)
      if (g.getCell(cx + dx, cy + dy) < 0.5f) return true;  // getCell is 0.5 outside the grid
  return false;
}
}  // namespace

ScanAgreement scanAgreement(const COccupancyGridMap2D& grid, const std::vector<PosedScan>& scans,
                            const ScanAgreementParams& params) {
  ScanAgreement a;
  std::size_t occupied = 0, near = 0, free = 0;
  for (const auto& s : scans) {
    const common::Pose2 T_map_sensor = s.T_map_base * detail::fromMrpt(s.scan->sensorPose);
    for (std::size_t i = 0; i < s.scan->getScanSize(); i += std::max<std::size_t>(params.beam_stride, 1)) {
      const double r = s.scan->getScanRange(i);
      if (!s.scan->getScanRangeValidity(i) || r > params.max_range_m) continue;
      const double th = s.scan->getScanAngle(i);
      const Eigen::Vector2d ray(std::cos(th), std::sin(th));
      const Eigen::Vector2d end = T_map_sensor * Eigen::Vector2d(r * ray);
      const Eigen::Vector2d mid = T_map_sensor * Eigen::Vector2d(0.5 * r * ray);
      ++a.beams;
      occupied += grid.getPos(float(end.x()), float(end.y())) < 0.5f;
      near += occupiedNear(grid, end);
      free += grid.getPos(float(mid.x()), float(mid.y())) > 0.5f;
    }
  }
  if (a.beams == 0) return a;
  a.endpoint_occupied = double(occupied) / double(a.beams);
  a.endpoint_near_occupied = double(near) / double(a.beams);
  a.midbeam_free = double(free) / double(a.beams);
  return a;
}

}  // namespace slamnav::mapping
