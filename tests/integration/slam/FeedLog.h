// Test helper: a real log through the 2D pipeline as `slamnav map` feeds it —
// wheel odometry into the tracker, each 2D scan (with its stamp) and the wheel
// pose at it into Slam2D. `after_scan(n)` runs after the n-th scan (1-based);
// returning false stops the feed. Slam2D::finish() is left to the caller.
#pragma once

#include <mrpt/obs/CObservation2DRangeScan.h>

#include <cstddef>
#include <memory>
#include <string>

#include "slamnav/io/MeasurementStream.h"
#include "slamnav/odometry/ScanConversion.h"
#include "slamnav/slam/Slam2D.h"
#include "slamnav/slam/WheelOdometryTracker.h"

namespace slamnav::slam::test {

template <class AfterScan>
std::size_t feedLog(const std::string& path, const io::IngestParams& ingest, slam::Slam2D& slam, AfterScan&& after_scan) {
  slam::WheelOdometryTracker wheel;
  io::MeasurementStream stream(path, ingest);
  std::size_t scans = 0;
  while (auto m = stream.next()) {
    if (m->kind == io::SensorKind::WheelOdometry && m->odometry) wheel.addOdometry(m->stamp_s, *m->odometry);
    if (m->kind != io::SensorKind::Scan2D) continue;
    auto obs = std::dynamic_pointer_cast<mrpt::obs::CObservation2DRangeScan>(m->obs);
    if (!obs) continue;
    odometry::PolarScan polar = odometry::toPolarScan(*obs);
    polar.stamp_s = m->stamp_s;
    slam.addScan(polar, wheel.atScan(m->stamp_s, m->odometry));
    if (!after_scan(++scans, m->stamp_s)) break;
  }
  return scans;
}

inline std::size_t feedLog(const std::string& path, const io::IngestParams& ingest, slam::Slam2D& slam) {
  return feedLog(path, ingest, slam, [](std::size_t, double) { return true; });
}

}  // namespace slamnav::slam::test
