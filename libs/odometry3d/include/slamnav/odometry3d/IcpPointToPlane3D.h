// Point-to-plane ICP (Chen & Medioni 1992) with a robust kernel, Gauss-Newton
// on SE(3); target points without a normal (edges, clutter) give point-to-point
// residuals. Degenerate directions keep the guess (Zhang, Kaess & Singh, ICRA 2016).
#pragma once

#include "slamnav/odometry3d/Registration3D.h"

namespace slamnav::odometry3d {

class IcpPointToPlane3D : public Registration3D {
 public:
  explicit IcpPointToPlane3D(const Matcher3DParams& p) : p_(p) {}
  Registration3DResult align(const Cloud3& source, const Target3D& target, const Eigen::Isometry3d& guess,
                             const AlignOptions& options = {}) const override;
  std::string name() const override { return "icp"; }

 private:
  Matcher3DParams p_;
};

}  // namespace slamnav::odometry3d
