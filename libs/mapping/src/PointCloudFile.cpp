#include "slamnav/mapping/PointCloudFile.h"

#include <charconv>
#include <mrpt/maps/CSimplePointsMap.h>
#include <string>

#include "slamnav/common/AtomicFile.h"

namespace slamnav::mapping {

namespace {
// "%.4f %.4f %.4f\n" per point; std::to_chars gives printf's digits (exact
// decimal rounding of the same double) at a fraction of its cost.
void writePoints(std::ostream& o, const mrpt::maps::CSimplePointsMap& points) {
  const auto& xs = points.getPointsBufferRef_x();
  const auto& ys = points.getPointsBufferRef_y();
  const auto& zs = points.getPointsBufferRef_z();
  std::string text;
  text.reserve(xs.size() * 30);
  char buf[192];  // three floats of up to 45 characters each in fixed notation
  for (std::size_t i = 0; i < xs.size(); ++i) {
    char* p = buf;
    for (const float v : {xs[i], ys[i], zs[i]}) {
      p = std::to_chars(p, buf + sizeof buf - 2, double(v), std::chars_format::fixed, 4).ptr;
      *p++ = ' ';
    }
    p[-1] = '\n';
    text.append(buf, p);
  }
  o << text;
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
