#include "VelodyneLog.h"

#include <mrpt/io/CFileGZInputStream.h>
#include <mrpt/obs/CObservationVelodyneScan.h>
#include <mrpt/obs/CRawlog.h>
#include <mrpt/serialization/CArchive.h>
#include <mrpt/system/datetime.h>
#include <stdexcept>

namespace slamnav::odometry3d::test {

namespace {
void add(const mrpt::obs::CObservation::Ptr& o, std::vector<VelodyneSweep>& out) {
  auto v = std::dynamic_pointer_cast<mrpt::obs::CObservationVelodyneScan>(o);
  if (!v) return;
  mrpt::obs::CObservationVelodyneScan::TGeneratePointCloudParameters gp;
  gp.generatePerPointTimestamp = true;
  gp.minDistance = 0.5f;
  v->generatePointCloud(gp);
  const auto& pc = v->point_cloud;
  VelodyneSweep s;
  const double stamp = mrpt::Clock::toDouble(v->timestamp);
  s.cloud.stamp_s = stamp;
  s.cloud.xyz.resize(3, Eigen::Index(pc.size()));
  s.cloud.time_s.resize(pc.size());
  s.cloud.ring.resize(pc.size());
  s.cloud.intensity.resize(pc.size());
  for (std::size_t i = 0; i < pc.size(); ++i) {
    s.cloud.xyz.col(Eigen::Index(i)) = Eigen::Vector3f(pc.x[i], pc.y[i], pc.z[i]);
    s.cloud.time_s[i] = pc.timestamp.size() == pc.size() ? float(mrpt::Clock::toDouble(pc.timestamp[i]) - stamp) : 0.f;
    s.cloud.ring[i] = std::uint8_t(pc.laser_id[i]);
    s.cloud.intensity[i] = float(pc.intensity[i]);
  }
  const auto H = v->sensorPose.getHomogeneousMatrixVal<mrpt::math::CMatrixDouble44>();
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) s.T_base_sensor.matrix()(r, c) = H(r, c);
  out.push_back(std::move(s));
}
}  // namespace

std::vector<VelodyneSweep> readVelodyneSweeps(const std::string& path, std::size_t max_sweeps) {
  mrpt::io::CFileGZInputStream in;
  if (!in.open(path)) throw std::runtime_error(path + ": cannot open");
  auto arch = mrpt::serialization::archiveFrom(in);
  mrpt::obs::CActionCollection::Ptr actions;
  mrpt::obs::CSensoryFrame::Ptr sf;
  mrpt::obs::CObservation::Ptr obs;
  std::size_t entry = 0;
  std::vector<VelodyneSweep> out;
  while (out.size() < max_sweeps && mrpt::obs::CRawlog::getActionObservationPairOrObservation(arch, actions, sf, obs, entry)) {
    if (obs) add(obs, out);
    if (sf)
      for (const auto& o : *sf) add(o, out);
  }
  return out;
}

}  // namespace slamnav::odometry3d::test
