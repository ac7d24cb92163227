// Simulated readings -> MRPT observations (the only place that builds them).
#pragma once

#include <mrpt/obs/CObservationGPS.h>
#include <mrpt/obs/CObservationIMU.h>
#include <mrpt/obs/CObservationOdometry.h>
#include <mrpt/obs/CObservationVelodyneScan.h>

#include "slamnav/sim3d/GpsSimulator.h"
#include "slamnav/sim3d/ImuSimulator.h"
#include "slamnav/sim3d/OdometrySimulator.h"
#include "slamnav/sim3d/Vlp16.h"

namespace slamnav::sim3d {

mrpt::poses::CPose3D toCPose3D(const Eigen::Isometry3d& T);

mrpt::obs::CObservationVelodyneScan::Ptr velodyneObservation(const Vlp16Sweep& sweep, double epoch_s,
                                                            const LidarParams& p);
mrpt::obs::CObservationIMU::Ptr imuObservation(const ImuReading& r, double epoch_s, const ImuSimParams& p);
/// Parses the fix's GGA and RMC sentences with MRPT's own NMEA parser.
mrpt::obs::CObservationGPS::Ptr gpsObservation(const GpsFix& f, double epoch_s, const GpsParams& p);
mrpt::obs::CObservationOdometry::Ptr odometryObservation(const OdometryReading& r, double epoch_s,
                                                         const OdometrySimParams& p);

}  // namespace slamnav::sim3d
