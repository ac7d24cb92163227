#include "PclBaseline.h"


#include <algorithm>
#include <vector>

#include "PclOdometry.h"
#include "slamnav/common/ThreadCpuClock.h"
#include "slamnav/io/CloudPoints.h"
#include "slamnav/io/MeasurementStream.h"
#include "slamnav/odometry3d/Cloud3.h"
#include "slamnav/odometry3d/Preprocess3D.h"

namespace slamnav::bench {

PclBaselineResult runPclBaseline(const std::string& rawlog, const std::string& method) {
  PclBaselineResult out;
  io::MeasurementStream stream(rawlog, io::IngestParams{});
  PclOdometry odo(method);
  const odometry3d::Preprocess3DParams pre;
  std::string label;
  std::vector<double> secs;
  while (auto m = stream.next()) {
    if (m->kind != io::SensorKind::Cloud3D) continue;
    if (label.empty()) label = m->label;
    if (m->label != label) continue;
    io::TimedCloud tc = io::timedCloudInSensorFrame(*m);
    const double t0 = common::threadCpuSeconds();  // after the decode, as ours
    if (tc.xyz.cols() == 0) continue;
    odometry3d::Cloud3 c;
    c.xyz = std::move(tc.xyz);
    c.stamp_s = m->stamp_s;
    const odometry3d::Cloud3 p = odometry3d::preprocess(odometry3d::transformCloud(c, m->T_base_sensor), pre);
    const Eigen::Isometry3d T = odo.update(p.xyz);
    secs.push_back(common::threadCpuSeconds() - t0);
    ++out.sweeps;
    if (!odo.lastConverged()) ++out.failed;
    eval::StampedPose sp;
    sp.stamp_s = m->stamp_s;
    sp.t_world_body = T.translation();
    sp.q_world_body = Eigen::Quaterniond(T.linear()).normalized();
    if (out.trajectory.empty() || sp.stamp_s > out.trajectory.poses().back().stamp_s) out.trajectory.append(sp);
  }
  if (!secs.empty()) {
    double sum = 0;
    for (double s : secs) sum += s;
    out.seconds_mean = sum / double(secs.size());
    std::sort(secs.begin(), secs.end());
    out.seconds_p95 = secs[std::min(secs.size() - 1, std::size_t(0.95 * double(secs.size())))];
  }
  return out;
}

}  // namespace slamnav::bench
