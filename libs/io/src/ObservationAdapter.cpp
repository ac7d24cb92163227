#include "ObservationAdapter.h"

#include "slamnav/io/Vlp16Decoder.h"

#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CObservation3DRangeScan.h>
#include <mrpt/obs/CObservationGPS.h>
#include <mrpt/obs/CObservationIMU.h>
#include <mrpt/obs/CObservationOdometry.h>
#include <mrpt/obs/CObservationPointCloud.h>
#include <mrpt/obs/CObservationVelodyneScan.h>
#include <mrpt/poses/CPose3D.h>

#include <cmath>

namespace slamnav::io {

using namespace mrpt::obs;

namespace {
SensorKind kindOf(const CObservation& o) {
  if (dynamic_cast<const CObservation2DRangeScan*>(&o)) return SensorKind::Scan2D;
  if (dynamic_cast<const CObservationVelodyneScan*>(&o) || dynamic_cast<const CObservationPointCloud*>(&o) ||
      dynamic_cast<const CObservation3DRangeScan*>(&o))
    return SensorKind::Cloud3D;
  if (dynamic_cast<const CObservationIMU*>(&o)) return SensorKind::Imu;
  if (dynamic_cast<const CObservationOdometry*>(&o)) return SensorKind::WheelOdometry;
  if (dynamic_cast<const CObservationGPS*>(&o)) return SensorKind::Gnss;
  return SensorKind::Other;
}

std::size_t filterInvalidRanges(CObservation2DRangeScan& scan) {
  std::size_t bad = 0;
  for (std::size_t i = 0; i < scan.getScanSize(); ++i) {
    const float r = scan.getScanRange(i);
    if (std::isfinite(r) && r >= 0) continue;
    ++bad;
    scan.setScanRange(i, 0.0f);
    scan.setScanRangeValidity(i, false);
  }
  return bad;
}
}  // namespace

std::string shortClassName(const CObservation& obs) {
  const std::string full = obs.GetRuntimeClass()->className;
  const auto colon = full.rfind(':');
  return colon == std::string::npos ? full : full.substr(colon + 1);
}

double stampSeconds(const CObservation& obs) {
  if (obs.timestamp == INVALID_TIMESTAMP) return 0.0;
  return mrpt::Clock::toDouble(obs.timestamp);
}

Eigen::Isometry3d toIsometry(const mrpt::poses::CPose3D& p) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.matrix() = p.getHomogeneousMatrixVal<mrpt::math::CMatrixDouble44>().asEigen();
  return T;
}

mrpt::poses::CPose3D toCPose3D(const Eigen::Isometry3d& T) {
  mrpt::math::CMatrixDouble44 M;
  M.asEigen() = T.matrix();
  return mrpt::poses::CPose3D(M);
}

std::size_t pointCount(CObservation& obs) {
  if (auto* s = dynamic_cast<CObservation2DRangeScan*>(&obs)) return s->getScanSize();
  if (auto* v = dynamic_cast<CObservationVelodyneScan*>(&obs)) {
    // Returns in the packets, counted without decoding (the sweep is decoded
    // once, by its consumer: timedCloudInSensorFrame).
    if (v->point_cloud.size() == 0 && !v->scan_packets.empty())
      return vlp16ReturnCount(reinterpret_cast<const std::uint8_t*>(v->scan_packets.data()), v->scan_packets.size());
    return v->point_cloud.size();
  }
  if (auto* p = dynamic_cast<CObservationPointCloud*>(&obs)) return p->pointcloud ? p->pointcloud->size() : 0;
  if (auto* d = dynamic_cast<CObservation3DRangeScan*>(&obs)) {
    if (d->hasPoints3D) return d->points3D_x.size();
    if (!d->hasRangeImage) return 0;
    std::size_t n = 0;
    const auto& R = d->rangeImage;
    for (int r = 0; r < R.rows(); ++r)
      for (int c = 0; c < R.cols(); ++c) n += R(r, c) != 0;
    return n;
  }
  return 0;
}

SourceMeasurement adaptObservation(const std::shared_ptr<CObservation>& obs, std::size_t record) {
  SourceMeasurement s;
  Measurement& m = s.m;
  m.obs = obs;
  m.kind = kindOf(*obs);
  m.label = obs->sensorLabel.empty() ? shortClassName(*obs) : obs->sensorLabel;
  m.stamp_s = stampSeconds(*obs);
  m.record = record;
  mrpt::poses::CPose3D pose;
  obs->getSensorPose(pose);
  m.T_base_sensor = toIsometry(pose);
  if (auto* scan = dynamic_cast<CObservation2DRangeScan*>(obs.get())) s.invalid_values = filterInvalidRanges(*scan);
  if (auto* odo = dynamic_cast<CObservationOdometry*>(obs.get()))
    m.odometry = common::Pose2(odo->odometry.x(), odo->odometry.y(), odo->odometry.phi());
  return s;
}

}  // namespace slamnav::io
