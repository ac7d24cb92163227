// Relative-pose factors (odometry, loop closures) with a full information matrix.
// Residual, as in the shared datasets README and Ceres' pose_graph examples:
//   e = [R_aᵀ(t_b − t_a) − t_ab ; rotation error],
// rotation error = wrap(θ_b − θ_a − θ_ab) in 2D, 2·vec(q_abᵀ ⊗ q_aᵀ ⊗ q_b) in 3D.
#pragma once

#include "slamnav/backend/Factor.h"

namespace slamnav::backend {

class RelativePoseFactor2 : public Factor {
 public:
  /// `T_a_b` = (x, y, yaw) of b in a; `information` 3×3 in (x, y, yaw) order.
  RelativePoseFactor2(Key a, Key b, const Eigen::Vector3d& T_a_b, const Eigen::Matrix3d& information,
                      FactorRole role);
  const Eigen::Vector3d& measurement() const { return T_a_b_; }

  const char* typeName() const override { return "EDGE_SE2"; }
  VariableKind expectedKind(std::size_t) const override { return VariableKind::Se2; }
  Residual residual(const VariableRefs& vars) const override;
  void linearize(const VariableRefs& vars, Linearization& out) const override;
  double chi2(const VariableRefs& vars) const override;

 private:
  Eigen::Vector3d T_a_b_;
  Eigen::Matrix3d omega_;  ///< information() as a fixed-size matrix (the χ² hot path)
};

class RelativePoseFactor3 : public Factor {
 public:
  /// `information` 6×6 in (x, y, z, rx, ry, rz) order of the residual.
  RelativePoseFactor3(Key a, Key b, const Eigen::Vector3d& t_a_b, const Eigen::Quaterniond& q_a_b,
                      const Eigen::Matrix<double, 6, 6>& information, FactorRole role);
  const Eigen::Vector3d& translation() const { return t_a_b_; }
  const Eigen::Quaterniond& rotation() const { return q_a_b_; }

  const char* typeName() const override { return "EDGE_SE3:QUAT"; }
  VariableKind expectedKind(std::size_t) const override { return VariableKind::Se3; }
  Residual residual(const VariableRefs& vars) const override;
  void linearize(const VariableRefs& vars, Linearization& out) const override;

 private:
  Eigen::Vector3d t_a_b_;
  Eigen::Quaterniond q_a_b_;
};

/// ∂(2·vec(q ⊗ Exp(δ)))/∂δ at δ = 0: w·I + [v]× (shared by 3D factors).
Eigen::Matrix3d quaternionRightJacobian(const Eigen::Quaterniond& q);
Eigen::Matrix3d skew(const Eigen::Vector3d& v);

}  // namespace slamnav::backend
