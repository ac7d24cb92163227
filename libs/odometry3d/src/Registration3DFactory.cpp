#include <stdexcept>

#include "slamnav/odometry3d/HybridMatcher3D.h"

namespace slamnav::odometry3d {

std::unique_ptr<Registration3D> makeRegistration3D(const Matcher3DParams& p) {
  if (p.method == "ndt") return std::make_unique<NdtMatcher3D>(p);
  if (p.method == "icp") return std::make_unique<IcpPointToPlane3D>(p);
  if (p.method == "hybrid") return std::make_unique<HybridMatcher3D>(p);
  throw std::invalid_argument("unknown [matcher3d] method '" + p.method + "' (ndt | icp | hybrid)");
}

}  // namespace slamnav::odometry3d
