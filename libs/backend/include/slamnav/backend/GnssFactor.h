// GNSS position factor with lever arm: the antenna at p_base_antenna (base
// frame) is measured at p_map_antenna. Residual t + R·lever − p_measured, 2D
// (Se2 pose, 2×2 information) or 3D (Se3 pose, 3×3 information).
#pragma once

#include "slamnav/backend/Factor.h"

namespace slamnav::backend {

class GnssFactor : public Factor {
 public:
  GnssFactor(Key k, VariableKind pose_kind, const Eigen::VectorXd& p_map_antenna,
             const Eigen::VectorXd& p_base_antenna, const Eigen::MatrixXd& information);
  const char* typeName() const override { return "GNSS"; }
  VariableKind expectedKind(std::size_t) const override { return kind_; }
  Residual residual(const VariableRefs& vars) const override;
  void linearize(const VariableRefs& vars, Linearization& out) const override;

 private:
  VariableKind kind_;
  Eigen::Vector3d measured_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d lever_ = Eigen::Vector3d::Zero();
};

}  // namespace slamnav::backend
