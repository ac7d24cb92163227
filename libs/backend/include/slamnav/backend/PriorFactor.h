// Absolute pose priors (anchors, map-frame constraints): residual x ⊟ x_prior,
// same rotation error definition as RelativePoseFactor.
#pragma once

#include "slamnav/backend/Factor.h"

namespace slamnav::backend {

class PriorFactor2 : public Factor {
 public:
  PriorFactor2(Key k, const Eigen::Vector3d& T_map_base, const Eigen::Matrix3d& information);
  const char* typeName() const override { return "PRIOR_SE2"; }
  VariableKind expectedKind(std::size_t) const override { return VariableKind::Se2; }
  Residual residual(const VariableRefs& vars) const override;
  void linearize(const VariableRefs& vars, Linearization& out) const override;

 private:
  Eigen::Vector3d prior_;
};

class PriorFactor3 : public Factor {
 public:
  PriorFactor3(Key k, const Eigen::Vector3d& t, const Eigen::Quaterniond& q,
               const Eigen::Matrix<double, 6, 6>& information);
  const char* typeName() const override { return "PRIOR_SE3"; }
  VariableKind expectedKind(std::size_t) const override { return VariableKind::Se3; }
  Residual residual(const VariableRefs& vars) const override;
  void linearize(const VariableRefs& vars, Linearization& out) const override;

 private:
  Eigen::Vector3d t_;
  Eigen::Quaterniond q_;
};

}  // namespace slamnav::backend
