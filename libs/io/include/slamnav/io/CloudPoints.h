// The points of a scan or cloud measurement in its sensor frame, as plain
// Eigen: valid 2D ray endpoints (z = 0), decoded Velodyne packets, point
// cloud observations and unprojected depth images.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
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
  /// "vlp16" (our decoder, libs/io Vlp16Decoder.h), "mrpt" (MRPT's decoder: other
  /// Velodyne models), "points" (point clouds, depth images, 2D scans).
  std::string decoder = "points";
  std::string warning;  ///< non-empty when the sweep was decoded with a fallback (say why)
};

/// Like cloudPointsInSensorFrame, with per-point time and ring where the
/// observation carries them. VLP-16 / Puck Hi-Res packets go through our decoder
/// (Vlp16Decoder.h: both firings of every block, exact firing time of every
/// channel, dual return), with the observation's calibration when it has 16
/// lasers, else the datasheet's, and its minRange / maxRange. time_s is relative
/// to m.stamp_s: the packets' own clock when it agrees with the stamp within
/// 1 s (microseconds past the hour), else the stamp is taken as the first firing.
/// Other Velodyne models: MRPT's decoder (per-packet time), `warning` says so.
/// Point clouds and depth images give points only. NaN/inf points are dropped
/// with their attributes. Throws common::InputError (record m.record) on a
/// malformed VLP-16 packet.
TimedCloud timedCloudInSensorFrame(const Measurement& m);

}  // namespace slamnav::io
