// 3D NDT (Magnusson, "The three-dimensional normal-distributions transform",
// PhD thesis 2009, ch. 6): Gauss-Newton on the point-to-distribution score
// -d1 exp(-d2/2 e' S^-1 e) over the target's voxel Gaussians (DIRECT7 cells).
#pragma once

#include "slamnav/odometry3d/Registration3D.h"

namespace slamnav::odometry3d {

class NdtMatcher3D : public Registration3D {
 public:
  explicit NdtMatcher3D(const Matcher3DParams& p) : p_(p) {}
  Registration3DResult align(const Cloud3& source, const Target3D& target, const Eigen::Isometry3d& guess,
                             const AlignOptions& options = {}) const override;
  std::string name() const override { return "ndt"; }

 private:
  Matcher3DParams p_;
};

}  // namespace slamnav::odometry3d
