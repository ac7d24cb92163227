#include "Observations.h"

#include <mrpt/hwdrivers/CGPSInterface.h>

#include <cstring>
#include <stdexcept>

namespace slamnav::sim3d {

using namespace mrpt::obs;

static_assert(sizeof(CObservationVelodyneScan::TVelodyneRawPacket) == std::tuple_size<Vlp16Packet>::value,
              "MRPT's VLP-16 packet layout is the 1206-byte UDP payload");

mrpt::poses::CPose3D toCPose3D(const Eigen::Isometry3d& T) {
  mrpt::math::CMatrixDouble44 M;
  M.asEigen() = T.matrix();
  return mrpt::poses::CPose3D(M);
}

CObservationVelodyneScan::Ptr velodyneObservation(const Vlp16Sweep& sweep, double epoch_s, const LidarParams& p) {
  auto o = CObservationVelodyneScan::Create();
  o->sensorLabel = p.label;
  o->timestamp = mrpt::Clock::fromDouble(epoch_s + sweep.stamp_s);
  o->originalReceivedTimestamp = o->timestamp;
  o->has_satellite_timestamp = true;
  o->minRange = p.min_range_m;
  o->maxRange = p.max_range_m;
  o->sensorPose = toCPose3D(poseFromVector(p.pose_on_base));
  o->calibration = VelodyneCalibration::LoadDefaultCalibration("VLP16");
  o->scan_packets.resize(sweep.packets.size());
  for (std::size_t i = 0; i < sweep.packets.size(); ++i)
    std::memcpy(&o->scan_packets[i], sweep.packets[i].data(), sweep.packets[i].size());
  return o;
}

CObservationIMU::Ptr imuObservation(const ImuReading& r, double epoch_s, const ImuSimParams& p) {
  auto o = CObservationIMU::Create();
  o->sensorLabel = p.label;
  o->timestamp = mrpt::Clock::fromDouble(epoch_s + r.sample.stamp_s);
  o->sensorPose = toCPose3D(poseFromVector(p.pose_on_base));
  o->set(IMU_X_ACC, r.sample.accel_mps2.x());
  o->set(IMU_Y_ACC, r.sample.accel_mps2.y());
  o->set(IMU_Z_ACC, r.sample.accel_mps2.z());
  o->set(IMU_WX, r.sample.gyro_radps.x());
  o->set(IMU_WY, r.sample.gyro_radps.y());
  o->set(IMU_WZ, r.sample.gyro_radps.z());
  return o;
}

CObservationGPS::Ptr gpsObservation(const GpsFix& f, double epoch_s, const GpsParams& p) {
  auto o = CObservationGPS::Create();
  o->sensorLabel = p.label;
  o->sensorPose = mrpt::poses::CPose3D(p.antenna_on_base[0], p.antenna_on_base[1], p.antenna_on_base[2], 0, 0, 0);
  for (const auto* s : {&f.gga, &f.rmc})
    if (!mrpt::hwdrivers::CGPSInterface::parse_NMEA(*s, *o))
      throw std::logic_error("MRPT rejected a simulated NMEA sentence: " + *s);
  // Our stamps, after the parser (it stamps with the wall clock); the NMEA time of day has no date.
  o->has_satellite_timestamp = false;
  o->timestamp = o->originalReceivedTimestamp = mrpt::Clock::fromDouble(epoch_s + f.stamp_s);
  return o;
}

CObservationOdometry::Ptr odometryObservation(const OdometryReading& r, double epoch_s, const OdometrySimParams& p) {
  auto o = CObservationOdometry::Create();
  o->sensorLabel = p.label;
  o->timestamp = mrpt::Clock::fromDouble(epoch_s + r.stamp_s);
  o->odometry = mrpt::poses::CPose2D(r.pose.x, r.pose.y, r.pose.yaw);
  o->hasVelocities = true;
  o->velocityLocal = mrpt::math::TTwist2D(r.speed_mps, 0.0, r.yaw_rate_radps);
  o->hasEncodersInfo = false;
  return o;
}

}  // namespace slamnav::sim3d
