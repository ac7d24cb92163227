#include "slamnav/mapping/PcdFile.h"

#include <ostream>

#include "slamnav/common/AtomicFile.h"
#include "slamnav/common/Error.h"

namespace slamnav::mapping {

void writePointCloudPcd(const std::string& path, const Eigen::Matrix3Xf& points, const std::vector<float>& intensity) {
  const bool has_i = !intensity.empty();
  if (has_i && intensity.size() != static_cast<std::size_t>(points.cols()))
    throw common::Error(path + ": " + std::to_string(intensity.size()) + " intensities for " +
                        std::to_string(points.cols()) + " points");
  common::writeFileAtomically(path, [&](std::ostream& o) {
    const long n = points.cols();
    o << "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\n";
    o << (has_i ? "FIELDS x y z intensity\nSIZE 4 4 4 4\nTYPE F F F F\nCOUNT 1 1 1 1\n"
                : "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n");
    o << "WIDTH " << n << "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " << n << "\nDATA binary\n";
    for (long i = 0; i < n; ++i) {
      const float p[4] = {points(0, i), points(1, i), points(2, i), has_i ? intensity[std::size_t(i)] : 0.0f};
      o.write(reinterpret_cast<const char*>(p), static_cast<std::streamsize>((has_i ? 4 : 3) * sizeof(float)));
    }
  });
}

}  // namespace slamnav::mapping
