#include "slamnav/eval/SpatialAlignment.h"

#include <Eigen/Geometry>
#include <cassert>

namespace slamnav::eval {

std::optional<Eigen::Matrix4d> alignSpatial(const std::vector<Eigen::Vector3d>& src,
                                            const std::vector<Eigen::Vector3d>& dst, bool with_scale) {
  assert(src.size() == dst.size());
  const Eigen::Index n = Eigen::Index(src.size());
  if (n < 3) return std::nullopt;
  Eigen::Matrix3Xd a(3, n), b(3, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    a.col(i) = src[std::size_t(i)];
    b.col(i) = dst[std::size_t(i)];
  }
  const Eigen::Vector3d mean = a.rowwise().mean();
  if ((a.colwise() - mean).squaredNorm() < 1e-18) return std::nullopt;
  return Eigen::Matrix4d(Eigen::umeyama(a, b, with_scale));
}

}  // namespace slamnav::eval
