#include "slamnav/sim/Lidar.h"

#include <mrpt/core/Clock.h>
#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/obs/CObservation2DRangeScan.h>

#include <cmath>

#include "slamnav/sim/WorldMap.h"

namespace slamnav::sim {

Lidar::Lidar(const LidarParams& params) : params_(params), rng_(params.seed) {}

std::shared_ptr<mrpt::obs::CObservation2DRangeScan> Lidar::scan(const WorldMap& world, const common::Pose2& T_world_base,
                                                                const std::vector<Shape2>& obstacles, double stamp_s) {
  auto obs = std::make_shared<mrpt::obs::CObservation2DRangeScan>();
  obs->sensorLabel = "LIDAR";
  obs->aperture = static_cast<float>(params_.fov_deg * M_PI / 180.0);
  // MRPT 2.5's simulator reports no return beyond ~0.8 maxRange: simulate
  // farther, then cut at our own maximum below.
  obs->maxRange = static_cast<float>(1.5 * params_.max_range_m + 1.0);
  obs->rightToLeft = true;
  obs->sensorPose = mrpt::poses::CPose3D(params_.mount_x_m, 0, params_.mount_z_m, 0, 0, 0);
  obs->stdError = static_cast<float>(params_.range_noise_std_m);
  obs->timestamp = mrpt::Clock::fromDouble(stamp_s);
  // 1. Static world, noise-free (our own generator adds noise reproducibly).
  world.grid().laserScanSimulator(*obs, mrpt::poses::CPose2D(T_world_base.x, T_world_base.y, T_world_base.yaw),
                                  WorldMap::kFreeAbove, static_cast<size_t>(params_.beams), 0.0f);
  obs->maxRange = static_cast<float>(params_.max_range_m);
  // 2. Moving obstacles in front of the static hit shorten the ray.
  const common::Pose2 T_world_laser = T_world_base * common::Pose2(params_.mount_x_m, 0, 0);
  const Eigen::Vector2d origin = T_world_laser.translation();
  const size_t n = obs->getScanSize();
  const double da = n > 1 ? obs->aperture / (n - 1) : 0.0;
  std::normal_distribution<double> noise(0.0, params_.range_noise_std_m);
  for (size_t i = 0; i < n; ++i) {
    const double a = T_world_laser.yaw - 0.5 * obs->aperture + i * da;
    const Eigen::Vector2d dir(std::cos(a), std::sin(a));
    double r = obs->getScanRangeValidity(i) ? obs->getScanRange(i) : params_.max_range_m + 1.0;
    for (const auto& s : obstacles) {
      if ((s.center() - origin).norm() - s.boundingRadius() > r) continue;
      if (const auto t = s.rayHit(origin, dir); t && *t < r) r = *t;
    }
    const bool valid = r <= params_.max_range_m;
    // 3. Range noise on valid returns (never negative).
    const double measured = valid ? std::max(0.0, r + (params_.range_noise_std_m > 0 ? noise(rng_) : 0.0)) : params_.max_range_m;
    obs->setScanRange(i, static_cast<float>(measured));
    obs->setScanRangeValidity(i, valid);
  }
  return obs;
}

}  // namespace slamnav::sim
