// Internal: MRPT observation -> Measurement (kind, label, stamp, sensor pose,
// odometry), filtering NaN/inf ranges of 2D scans.
#pragma once

#include <Eigen/Geometry>
#include <cstddef>
#include <memory>

#include "RecordSource.h"

namespace mrpt::obs {
class CObservation;
}
namespace mrpt::poses {
class CPose3D;
}

namespace slamnav::io {

SourceMeasurement adaptObservation(const std::shared_ptr<mrpt::obs::CObservation>& obs, std::size_t record);

/// "CObservation2DRangeScan": the class name without namespace (label of unlabelled observations).
std::string shortClassName(const mrpt::obs::CObservation& obs);

/// MRPT timestamp in seconds; 0 for INVALID_TIMESTAMP.
double stampSeconds(const mrpt::obs::CObservation& obs);

Eigen::Isometry3d toIsometry(const mrpt::poses::CPose3D& p);
mrpt::poses::CPose3D toCPose3D(const Eigen::Isometry3d& T);

/// Rays (2D), points (3D clouds, decoding Velodyne packets into the observation), else 0.
std::size_t pointCount(mrpt::obs::CObservation& obs);

}  // namespace slamnav::io
