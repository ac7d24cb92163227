#include "slamnav/io/ImuRateCheck.h"

#include <cstdio>

namespace slamnav::io {

std::vector<ImuRateCheck> checkImuRates(const StreamReport& report) {
  std::vector<ImuRateCheck> out;
  for (const auto& imu : report.labels) {
    if (imu.kind != SensorKind::Imu || imu.rateHz() <= 0) continue;
    for (const auto& lidar : report.labels) {
      if ((lidar.kind != SensorKind::Cloud3D && lidar.kind != SensorKind::Scan2D) || lidar.rateHz() <= 0) continue;
      ImuRateCheck c;
      c.imu_label = imu.label;
      c.lidar_label = lidar.label;
      c.imu_hz = imu.rateHz();
      c.lidar_hz = lidar.rateHz();
      c.ok = c.imu_hz >= 2.0 * c.lidar_hz;
      if (!c.ok) {
        char buf[256];
        std::snprintf(buf, sizeof buf, "IMU '%s' at %.1f Hz is below 2x the lidar '%s' rate (%.1f Hz)",
                      c.imu_label.c_str(), c.imu_hz, c.lidar_label.c_str(), c.lidar_hz);
        c.message = buf;
      }
      out.push_back(c);
    }
  }
  return out;
}

}  // namespace slamnav::io
