// The points of a scan or cloud measurement in its sensor frame, as plain
// Eigen: valid 2D ray endpoints (z = 0), decoded Velodyne packets, point
// cloud observations and unprojected depth images.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "slamnav/io/Measurement.h"

namespace slamnav::io {

/// 3xN points in the sensor frame; empty for kinds without points.
/// NaN/inf points are dropped.
Eigen::Matrix3Xf cloudPointsInSensorFrame(const Measurement& m);

/// A 3D sweep with what the sensor knows about each point.
struct TimedCloud {
  Eigen::Matrix3Xf xyz;            ///< sensor frame
  std::vector<float> time_s;       ///< per point, relative to the measurement's stamp_s (empty: unknown)
  std::vector<std::uint8_t> ring;  ///< laser id (empty: unknown)
  std::vector<float> intensity;    ///< empty: unknown
};

/// Like cloudPointsInSensorFrame, with per-point time and ring where the
/// observation carries them: CObservationVelodyneScan packets are decoded with
/// per-point stamps (MRPT's firing-time model) and laser ids; point clouds and
/// depth images give points only. NaN/inf points are dropped with their attributes.
TimedCloud timedCloudInSensorFrame(const Measurement& m);

}  // namespace slamnav::io
