// Adapter from MRPT's laser observation to our PolarScan. The only odometry
// file that sees MRPT types, so the cores stay MRPT-free.
#pragma once

#include "slamnav/odometry/Scan.h"

namespace mrpt::obs {
class CObservation2DRangeScan;
}

namespace slamnav::odometry {

/// Honours aperture, rightToLeft, per-beam validity and sensorPose (projected to
/// the plane; an upside-down mounting mirrors the bearings). NaN/inf ranges are
/// passed through and dropped by preprocessing. stamp_s is seconds since epoch.
PolarScan toPolarScan(const mrpt::obs::CObservation2DRangeScan& obs);

}  // namespace slamnav::odometry
