#include "slamnav/io/CloudPoints.h"

#include "slamnav/common/Error.h"
#include "slamnav/io/Vlp16Decoder.h"

#include <mrpt/maps/CSimplePointsMap.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CObservation3DRangeScan.h>
#include <mrpt/obs/CObservationPointCloud.h>
#include <mrpt/obs/CObservationVelodyneScan.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace slamnav::io {
namespace {

using namespace mrpt::obs;

Eigen::Matrix3Xf finiteColumns(const std::vector<float>& x, const std::vector<float>& y, const std::vector<float>& z) {
  Eigen::Matrix3Xf P(3, static_cast<Eigen::Index>(x.size()));
  Eigen::Index n = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i]) || !std::isfinite(y[i]) || !std::isfinite(z[i])) continue;
    P.col(n++) = Eigen::Vector3f(x[i], y[i], z[i]);
  }
  return P.leftCols(n);
}

Eigen::Matrix3Xf fromPointsMap(const mrpt::maps::CPointsMap& map) {
  const auto& xs = map.getPointsBufferRef_x();
  const auto& ys = map.getPointsBufferRef_y();
  const auto& zs = map.getPointsBufferRef_z();
  return finiteColumns(std::vector<float>(xs.begin(), xs.end()), std::vector<float>(ys.begin(), ys.end()),
                       std::vector<float>(zs.begin(), zs.end()));
}

Eigen::Matrix3Xf fromScan(const CObservation2DRangeScan& s) {
  std::vector<float> x, y, z;
  for (std::size_t i = 0; i < s.getScanSize(); ++i) {
    if (!s.getScanRangeValidity(i)) continue;
    const float a = s.getScanAngle(i), r = s.getScanRange(i);
    x.push_back(r * std::cos(a));
    y.push_back(r * std::sin(a));
    z.push_back(0.0f);
  }
  return finiteColumns(x, y, z);
}

Eigen::Matrix3Xf fromDepth(CObservation3DRangeScan& d) {
  if (d.hasPoints3D) return finiteColumns(d.points3D_x, d.points3D_y, d.points3D_z);
  if (!d.hasRangeImage) return {};
  mrpt::maps::CSimplePointsMap map;
  mrpt::obs::T3DPointsProjectionParams pp;
  pp.takeIntoAccountSensorPoseOnRobot = false;
  d.unprojectInto(map, pp);
  return fromPointsMap(map);
}

}  // namespace

namespace {
bool isVlp16(const CObservationVelodyneScan& v) {
  if (v.scan_packets.empty()) return false;
  const std::uint8_t id = velodyneProductId(reinterpret_cast<const std::uint8_t*>(&v.scan_packets[0]));
  return id == kVlp16ProductId || id == kPuckHiResProductId;
}

TimedCloud decodeOurs(const Measurement& m, const CObservationVelodyneScan& v) {
  static_assert(sizeof(CObservationVelodyneScan::TVelodyneRawPacket) == kVlp16PacketBytes,
                "MRPT stores the 1206-byte UDP payload");
  std::vector<Vlp16Laser> calib;
  if (v.calibration.laser_corrections.size() == 16) {
    for (const auto& l : v.calibration.laser_corrections)
      calib.push_back({l.verticalCorrection * M_PI / 180.0, l.verticalOffsetCorrection, l.horizontalOffsetCorrection,
                       l.distanceCorrection, l.azimuthCorrection * M_PI / 180.0});
  } else {
    calib = vlp16DatasheetCalibration();
  }
  Vlp16DecodeParams dp;
  if (v.minRange > 0) dp.min_range_m = v.minRange;
  if (v.maxRange > dp.min_range_m) dp.max_range_m = v.maxRange;
  Vlp16Points pts;
  try {
    pts = decodeVlp16(reinterpret_cast<const std::uint8_t*>(v.scan_packets.data()), v.scan_packets.size(), calib, dp);
  } catch (const Vlp16FormatError& e) {
    throw common::InputError("CObservationVelodyneScan '" + m.label + "'", m.record, e.what());
  }
  // The first packet's stamp (microseconds past the hour) on the stamp's clock, when they agree.
  const double hour = std::floor(m.stamp_s / 3600.0) * 3600.0;
  double first = hour + 1e-6 * v.scan_packets[0].gps_timestamp();
  if (first - m.stamp_s > 1800) first -= 3600;
  if (m.stamp_s - first > 1800) first += 3600;
  const float offset = std::abs(first - m.stamp_s) < 1.0 ? float(first - m.stamp_s) : 0.0f;
  TimedCloud c;
  c.decoder = "vlp16";
  c.xyz = std::move(pts.xyz);
  c.time_s = std::move(pts.time_s);
  if (offset != 0.0f)
    for (float& t : c.time_s) t += offset;
  c.ring = std::move(pts.ring);
  c.intensity = std::move(pts.intensity);
  return c;
}

TimedCloud decodeMrpt(const Measurement& m, CObservationVelodyneScan& v) {
  TimedCloud c;
  c.decoder = "mrpt";
  if (!v.scan_packets.empty()) {
    c.warning = "CObservationVelodyneScan '" + m.label + "' (record " + std::to_string(m.record) +
                ") is not a VLP-16: decoded by MRPT (per-packet point time)";
    if (v.point_cloud.size() == 0 || v.point_cloud.timestamp.size() != v.point_cloud.size()) {
      CObservationVelodyneScan::TGeneratePointCloudParameters gp;
      gp.generatePerPointTimestamp = true;
      v.generatePointCloud(gp);
    }
  }
  const auto& pc = v.point_cloud;
  const bool has_time = pc.timestamp.size() == pc.size();
  const bool has_ring = pc.laser_id.size() == pc.size();
  const bool has_int = pc.intensity.size() == pc.size();
  c.xyz.resize(3, static_cast<Eigen::Index>(pc.size()));
  Eigen::Index n = 0;
  for (std::size_t i = 0; i < pc.size(); ++i) {
    if (!std::isfinite(pc.x[i]) || !std::isfinite(pc.y[i]) || !std::isfinite(pc.z[i])) continue;
    c.xyz.col(n++) = Eigen::Vector3f(pc.x[i], pc.y[i], pc.z[i]);
    if (has_time) c.time_s.push_back(static_cast<float>(mrpt::Clock::toDouble(pc.timestamp[i]) - m.stamp_s));
    if (has_ring) c.ring.push_back(static_cast<std::uint8_t>(std::max<int>(0, pc.laser_id[i])));
    if (has_int) c.intensity.push_back(static_cast<float>(pc.intensity[i]));
  }
  c.xyz.conservativeResize(3, n);
  return c;
}
}  // namespace

Eigen::Matrix3Xf cloudPointsInSensorFrame(const Measurement& m) {
  CObservation* o = m.obs.get();
  if (auto* s = dynamic_cast<CObservation2DRangeScan*>(o)) return fromScan(*s);
  if (auto* v = dynamic_cast<CObservationVelodyneScan*>(o)) {
    if (isVlp16(*v)) return decodeOurs(m, *v).xyz;
    if (v->point_cloud.size() == 0 && !v->scan_packets.empty()) v->generatePointCloud();
    return finiteColumns(v->point_cloud.x, v->point_cloud.y, v->point_cloud.z);
  }
  if (auto* p = dynamic_cast<CObservationPointCloud*>(o))
    return p->pointcloud ? fromPointsMap(*p->pointcloud) : Eigen::Matrix3Xf();
  if (auto* d = dynamic_cast<CObservation3DRangeScan*>(o)) return fromDepth(*d);
  return {};
}

TimedCloud timedCloudInSensorFrame(const Measurement& m) {
  auto* v = dynamic_cast<CObservationVelodyneScan*>(m.obs.get());
  if (!v) {
    TimedCloud c;
    c.xyz = cloudPointsInSensorFrame(m);
    return c;
  }
  return isVlp16(*v) ? decodeOurs(m, *v) : decodeMrpt(m, *v);
}

}  // namespace slamnav::io
