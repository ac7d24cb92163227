// Test helper: a tiny CARMEN FLASER reader that puts every scan at its
// ground-truth pose from the matching .gt.tum (or at its odometry pose). CARMEN's ray i points at
// -90 + i deg (right to left): MRPT's symmetric scan of 179 deg turned by
// -0.5 deg (the convention libs/io measured on the published ground truth, and
// the one that puts most ACES endpoints on walls here too). Ranges >= 49 m = no echo.
#pragma once

#include <zlib.h>

#include <mrpt/obs/CObservation2DRangeScan.h>
#include <sstream>
#include <string>
#include <vector>

#include "slamnav/eval/TumFile.h"
#include "slamnav/mapping/PosedScan.h"

namespace testdata {

inline std::vector<slamnav::mapping::PosedScan> carmenScansAtGroundTruth(const std::string& log,
                                                                         const std::string& gt_tum,
                                                                         std::size_t max_scans,
                                                                         bool at_odometry = false) {
  const auto gt = slamnav::eval::readTum(gt_tum);
  std::vector<slamnav::mapping::PosedScan> out;
  gzFile f = gzopen(log.c_str(), "rb");
  if (!f) return out;
  std::vector<char> buf(1 << 16);
  while (out.size() < max_scans && gzgets(f, buf.data(), int(buf.size()))) {
    std::istringstream ss(buf.data());
    std::string tag;
    int n = 0;
    if (!(ss >> tag) || tag != "FLASER" || !(ss >> n)) continue;
    auto scan = mrpt::obs::CObservation2DRangeScan::Create();
    scan->aperture = float(179.0 * M_PI / 180.0);
    scan->sensorPose = mrpt::poses::CPose3D(0, 0, 0, -0.5 * M_PI / 180.0, 0, 0);
    scan->rightToLeft = true;
    scan->maxRange = 50.0f;
    scan->sensorLabel = "FLASER";
    scan->resizeScan(std::size_t(n));
    for (int i = 0; i < n; ++i) {
      float r = 0;
      ss >> r;
      scan->setScanRange(std::size_t(i), r);
      scan->setScanRangeValidity(std::size_t(i), r > 0.02f && r < 49.0f);
    }
    double x, y, th, ox, oy, oth, stamp;
    ss >> x >> y >> th >> ox >> oy >> oth >> stamp;
    scan->timestamp = mrpt::Clock::fromDouble(stamp);
    const auto i = gt.nearest(stamp, 1e-4);
    if (!i) continue;
    out.push_back({at_odometry ? slamnav::common::Pose2(x, y, th) : gt[*i].planar(), scan});
  }
  gzclose(f);
  return out;
}

}  // namespace testdata
