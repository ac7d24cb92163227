// Marginal covariances of selected variables: the matching blocks of H⁻¹ of
// the Gauss–Newton system at the current values (held/gauge variables have
// zero covariance, so covariances are relative to the anchor). Used for
// loop-closure gating (seed 000 §2.3 sizes loop noise by the covariance trace).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "slamnav/backend/BlockHessian.h"
#include "slamnav/backend/LinearSolver.h"
#include "slamnav/backend/PoseGraph.h"

namespace slamnav::backend {

struct MarginalCovariance {
  std::vector<Key> keys;
  std::vector<int> offsets;  ///< row of each key's block in `joint`
  Eigen::MatrixXd joint;     ///< joint covariance of all keys, in each tangent

  /// The block of key `i` (index into keys).
  Eigen::MatrixXd block(std::size_t i) const;
};

/// From a factorised system (solver holds H's factorisation); `vars` are variable indices.
MarginalCovariance covarianceFromFactorization(const PoseGraph& graph, const BlockHessian& system,
                                               const LinearSolver& solver, const std::vector<int>& vars);

/// Linearise and factorise the graph at its values, then extract `keys`.
/// nullopt when H is singular. GraphError for an unknown key.
std::optional<MarginalCovariance> marginalCovariance(const PoseGraph& graph, const std::vector<Key>& keys);

}  // namespace slamnav::backend
