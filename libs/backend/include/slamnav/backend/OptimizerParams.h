// Parameters of the batch optimiser ([optimizer] section of ini/optimize.ini).
#pragma once

#include <string>

#include "slamnav/backend/LinearSolver.h"
#include "slamnav/config/Field.h"

namespace slamnav::backend {

struct OptimizerParams {
  std::string algorithm = "levenberg_marquardt";
  int max_iterations = 100;
  double relative_decrease_tolerance = 1e-6;  ///< stop when (F − F_new)/F falls below (Ceres function_tolerance)
  double relative_step_tolerance = 1e-8;      ///< stop when |δ| ≤ tol·(|x| + tol) (Ceres parameter_tolerance)
  double gradient_tolerance = 1e-10;          ///< stop when max |g| falls below
  /// Initial LM damping relative to diag(H). Ceres starts at 1e-4; from a good
  /// (chordal) guess a near-Gauss–Newton start needs 3–5 iterations instead of 10–20.
  double initial_lambda = 1e-9;
  std::string linear_solver = "auto";

  template <class V>
  void visit(V& v) {
    v.field("algorithm", algorithm, "levenberg_marquardt or gauss_newton",
            config::Choices{{"levenberg_marquardt", "gauss_newton"}});
    v.field("max_iterations", max_iterations, "iteration cap (linear solves)", config::atLeast(1));
    v.field("relative_decrease_tolerance", relative_decrease_tolerance,
            "stop when the relative cost decrease of an accepted step is below this", config::nonNegative());
    v.field("relative_step_tolerance", relative_step_tolerance, "stop when |step| <= tol (|x| + tol)",
            config::nonNegative());
    v.field("gradient_tolerance", gradient_tolerance, "stop when max |gradient| is below this",
            config::nonNegative());
    v.field("initial_lambda", initial_lambda, "initial LM damping, relative to diag(H)", config::positive());
    v.field("linear_solver", linear_solver, "auto, eigen_ldlt or cholmod",
            config::Choices{linearSolverNames()});
  }
  void validate() const {
    if (linear_solver == "cholmod" && !haveCholmod())
      throw config::InvalidParam("linear_solver", "this build has no CHOLMOD (install libsuitesparse-dev)");
  }
};

}  // namespace slamnav::backend
