// NDT coarse -> point-to-plane ICP fine (seed 001 §3.1), with the seed's rule
// done right: the fine stage may rotate at most hybrid_rotation_window_deg away
// from the coarse result (the seed's code instead *applies* a 5° rotation to the
// ICP guess); outside the window the result is rotation_window_exceeded.
#pragma once

#include "slamnav/odometry3d/IcpPointToPlane3D.h"
#include "slamnav/odometry3d/NdtMatcher3D.h"

namespace slamnav::odometry3d {

class HybridMatcher3D : public Registration3D {
 public:
  explicit HybridMatcher3D(const Matcher3DParams& p) : p_(p), ndt_(p), icp_(p) {}
  Registration3DResult align(const Cloud3& source, const Target3D& target, const Eigen::Isometry3d& guess,
                             const AlignOptions& options = {}) const override;
  std::string name() const override { return "hybrid"; }

 private:
  Matcher3DParams p_;
  NdtMatcher3D ndt_;
  IcpPointToPlane3D icp_;
};

}  // namespace slamnav::odometry3d
