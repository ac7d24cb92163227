// The building blocks every solver here shares: evaluate the cost, linearise
// all factors into a BlockHessian, and apply a tangent step to the values.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "slamnav/backend/BlockHessian.h"
#include "slamnav/backend/PoseGraph.h"

namespace slamnav::backend {

struct Cost {
  double robust = 0;  ///< Σ ρ(s)
  double chi2 = 0;    ///< Σ s, s = rᵀΩr
};

Cost evaluateCost(const PoseGraph& graph, const std::vector<Variable>& values);
/// Fill H and g at `values`; returns the cost there.
Cost linearizeInto(const PoseGraph& graph, const std::vector<Variable>& values, BlockHessian& system);
/// values ⊞ delta for every variable in the system.
std::vector<Variable> applyStep(const std::vector<Variable>& values, const BlockHessian& system,
                                const Eigen::VectorXd& delta);
/// Norm of the stacked parameters (translations, angles / quaternions), for step tests.
double parameterNorm(const std::vector<Variable>& values);

}  // namespace slamnav::backend
