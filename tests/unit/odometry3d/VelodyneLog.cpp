#include "VelodyneLog.h"

#include <stdexcept>

#include "slamnav/io/CloudPoints.h"
#include "slamnav/io/MeasurementStream.h"

namespace slamnav::odometry3d::test {

std::vector<VelodyneSweep> readVelodyneSweeps(const std::string& path, std::size_t max_sweeps) {
  // The application's ingestion path: MeasurementStream + our VLP-16 decoder.
  io::MeasurementStream stream(path, io::IngestParams{});
  std::vector<VelodyneSweep> out;
  while (out.size() < max_sweeps) {
    const auto m = stream.next();
    if (!m) break;
    if (m->kind != io::SensorKind::Cloud3D) continue;
    io::TimedCloud tc = io::timedCloudInSensorFrame(*m);
    VelodyneSweep s;
    s.cloud.stamp_s = m->stamp_s;
    s.cloud.xyz = std::move(tc.xyz);
    s.cloud.time_s = std::move(tc.time_s);
    s.cloud.ring = std::move(tc.ring);
    s.cloud.intensity = std::move(tc.intensity);
    s.T_base_sensor = m->T_base_sensor;
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace slamnav::odometry3d::test
