#include "slamnav/mapping/PointCloudFile.h"

#include <cstdio>
#include <mrpt/maps/CSimplePointsMap.h>

#include "slamnav/common/AtomicFile.h"

namespace slamnav::mapping {

namespace {
void writePoints(std::ostream& o, const mrpt::maps::CSimplePointsMap& points) {
  const auto& xs = points.getPointsBufferRef_x();
  const auto& ys = points.getPointsBufferRef_y();
  const auto& zs = points.getPointsBufferRef_z();
  char buf[96];
  for (std::size_t i = 0; i < xs.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%.4f %.4f %.4f\n", xs[i], ys[i], zs[i]);
    o << buf;
  }
}
}  // namespace

void writePointCloudPly(const std::string& path, const mrpt::maps::CSimplePointsMap& points) {
  common::writeFileAtomically(path, [&](std::ostream& o) {
    o << "ply\nformat ascii 1.0\ncomment slamnav point map (map frame, metres)\nelement vertex " << points.size()
      << "\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
    writePoints(o, points);
  });
}

void writePointCloudText(const std::string& path, const mrpt::maps::CSimplePointsMap& points) {
  common::writeFileAtomically(path, [&](std::ostream& o) { writePoints(o, points); });
}

}  // namespace slamnav::mapping
