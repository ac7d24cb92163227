#include "slamnav/odometry/ScanConversion.h"

#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/system/datetime.h>

#include <cmath>

namespace slamnav::odometry {

PolarScan toPolarScan(const mrpt::obs::CObservation2DRangeScan& obs) {
  PolarScan s;
  const std::size_t n = obs.getScanSize();
  s.ranges_m.resize(n);
  s.valid.resize(n);
  // Bearings as CObservation2DRangeScan::getScanAngle() defines them.
  s.angles_rad = evenBearings(n, obs.aperture);
  if (!obs.rightToLeft)
    for (auto& a : s.angles_rad) a = -a;
  for (std::size_t i = 0; i < n; ++i) {
    s.ranges_m[i] = obs.getScanRange(i);
    s.valid[i] = obs.getScanRangeValidity(i) ? 1 : 0;
  }
  // Planar projection of the 6D sensor pose: the laser's x axis gives the yaw;
  // a laser whose z axis points down scans clockwise in the base frame.
  const auto R = obs.sensorPose.getRotationMatrix();
  const double yaw = std::atan2(R(1, 0), R(0, 0));
  if (R(2, 2) < 0)
    for (auto& a : s.angles_rad) a = -a;
  s.T_base_laser = common::Pose2(obs.sensorPose.x(), obs.sensorPose.y(), yaw);
  s.stamp_s = mrpt::Clock::toDouble(obs.timestamp);
  return s;
}

}  // namespace slamnav::odometry
