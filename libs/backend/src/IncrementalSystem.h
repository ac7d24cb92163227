// The whole-system Gauss–Newton state of IncrementalOptimizer in factorization = full.
#pragma once

#include "slamnav/backend/Gauge.h"
#include "slamnav/backend/IncrementalOptimizer.h"

namespace slamnav::backend {

struct IncrementalOptimizer::System {
  Gauge gauge;
  BlockHessian hessian;
  std::unique_ptr<LinearSolver> solver;
  bool factorized = false;
  System(const PoseGraph& g, Gauge gauge_in, const std::string& solver_name, int max_dim)
      : gauge(std::move(gauge_in)), hessian(g, gauge.held), solver(makeLinearSolver(solver_name, max_dim)) {
    solver->analyze(hessian.matrix());
  }
};

}  // namespace slamnav::backend
