// The points of a scan or cloud measurement in its sensor frame, as plain
// Eigen: valid 2D ray endpoints (z = 0), decoded Velodyne packets, point
// cloud observations and unprojected depth images.
#pragma once

#include <Eigen/Core>

#include "slamnav/io/Measurement.h"

namespace slamnav::io {

/// 3xN points in the sensor frame; empty for kinds without points.
/// NaN/inf points are dropped.
Eigen::Matrix3Xf cloudPointsInSensorFrame(const Measurement& m);

}  // namespace slamnav::io
