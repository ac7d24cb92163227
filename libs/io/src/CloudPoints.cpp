#include "slamnav/io/CloudPoints.h"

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

Eigen::Matrix3Xf cloudPointsInSensorFrame(const Measurement& m) {
  CObservation* o = m.obs.get();
  if (auto* s = dynamic_cast<CObservation2DRangeScan*>(o)) return fromScan(*s);
  if (auto* v = dynamic_cast<CObservationVelodyneScan*>(o)) {
    if (v->point_cloud.size() == 0 && !v->scan_packets.empty()) v->generatePointCloud();
    return finiteColumns(v->point_cloud.x, v->point_cloud.y, v->point_cloud.z);
  }
  if (auto* p = dynamic_cast<CObservationPointCloud*>(o))
    return p->pointcloud ? fromPointsMap(*p->pointcloud) : Eigen::Matrix3Xf();
  if (auto* d = dynamic_cast<CObservation3DRangeScan*>(o)) return fromDepth(*d);
  return {};
}

TimedCloud timedCloudInSensorFrame(const Measurement& m) {
  TimedCloud c;
  auto* v = dynamic_cast<CObservationVelodyneScan*>(m.obs.get());
  if (!v) {
    c.xyz = cloudPointsInSensorFrame(m);
    return c;
  }
  if (!v->scan_packets.empty() && (v->point_cloud.size() == 0 || v->point_cloud.timestamp.size() != v->point_cloud.size())) {
    CObservationVelodyneScan::TGeneratePointCloudParameters gp;
    gp.generatePerPointTimestamp = true;
    v->generatePointCloud(gp);
  }
  const auto& pc = v->point_cloud;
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

}  // namespace slamnav::io
