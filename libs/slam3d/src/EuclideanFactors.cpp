#include "slamnav/slam3d/EuclideanFactors.h"

namespace slamnav::slam3d {

VectorPriorFactor::VectorPriorFactor(backend::Key k, const Eigen::VectorXd& x0, const Eigen::MatrixXd& information)
    : Factor({k}, information, backend::FactorRole::Prior), x0_(x0) {}

backend::Residual VectorPriorFactor::residual(const backend::VariableRefs& vars) const { return vars[0]->vec - x0_; }

void VectorPriorFactor::linearize(const backend::VariableRefs& vars, backend::Linearization& out) const {
  out.r = residual(vars);
  out.J[0] = Eigen::MatrixXd::Identity(x0_.size(), x0_.size());
}

VectorBetweenFactor::VectorBetweenFactor(backend::Key i, backend::Key j, const Eigen::MatrixXd& information)
    : Factor({i, j}, information, backend::FactorRole::Imu) {}

backend::Residual VectorBetweenFactor::residual(const backend::VariableRefs& vars) const {
  return vars[1]->vec - vars[0]->vec;
}

void VectorBetweenFactor::linearize(const backend::VariableRefs& vars, backend::Linearization& out) const {
  out.r = residual(vars);
  const auto n = vars[0]->vec.size();
  out.J[0] = -Eigen::MatrixXd::Identity(n, n);
  out.J[1] = Eigen::MatrixXd::Identity(n, n);
}

}  // namespace slamnav::slam3d
