// Factors on Euclidean variables (velocities, IMU biases) that the IMU part of
// the keyframe graph needs: a prior (r = x - x0) and a random walk between two
// of them (r = x_j - x_i, information 1 / (sigma^2 dt)).
#pragma once

#include "slamnav/backend/Factor.h"

namespace slamnav::slam3d {

class VectorPriorFactor : public backend::Factor {
 public:
  VectorPriorFactor(backend::Key k, const Eigen::VectorXd& x0, const Eigen::MatrixXd& information);
  const char* typeName() const override { return "PRIOR_VECTOR"; }
  backend::VariableKind expectedKind(std::size_t) const override { return backend::VariableKind::Euclidean; }
  backend::Residual residual(const backend::VariableRefs& vars) const override;
  void linearize(const backend::VariableRefs& vars, backend::Linearization& out) const override;

 private:
  Eigen::VectorXd x0_;
};

class VectorBetweenFactor : public backend::Factor {
 public:
  VectorBetweenFactor(backend::Key i, backend::Key j, const Eigen::MatrixXd& information);
  const char* typeName() const override { return "RANDOM_WALK"; }
  backend::VariableKind expectedKind(std::size_t) const override { return backend::VariableKind::Euclidean; }
  backend::Residual residual(const backend::VariableRefs& vars) const override;
  void linearize(const backend::VariableRefs& vars, backend::Linearization& out) const override;
};

}  // namespace slamnav::slam3d
