// Batch sparse non-linear least squares over a PoseGraph: Levenberg–Marquardt
// (Nielsen's damping update, as Ceres) or Gauss–Newton, on-manifold steps,
// robust kernels by IRLS. Pure: the graph is not modified, values are returned.
#pragma once

#include <string>
#include <vector>

#include "slamnav/backend/OptimizerParams.h"
#include "slamnav/backend/PoseGraph.h"

namespace slamnav::backend {

enum class Termination {
  RelativeDecrease,    ///< converged: relative cost decrease below tolerance
  SmallStep,           ///< converged: step below tolerance
  SmallGradient,       ///< converged: gradient below tolerance
  MaxIterations,
  NoImprovement,       ///< Gauss–Newton step increased the cost (not taken)
  LinearSolverFailed,  ///< the system stayed indefinite even with damping
  NothingToOptimize,
};
const char* terminationName(Termination t);
bool converged(Termination t);

struct OptimizeResult {
  std::vector<Variable> values;  ///< optimised values, in graph order
  double initial_chi2 = 0, final_chi2 = 0;  ///< Σ rᵀΩr (without robust kernels)
  double initial_cost = 0, final_cost = 0;  ///< Σ ρ(rᵀΩr) (what is minimised)
  int iterations = 0;       ///< steps taken or tried (linear solves)
  int factorizations = 0;   ///< numeric factorisations of H (a final chord step reuses the last one)
  Termination termination = Termination::NothingToOptimize;
  double seconds = 0;
  std::string linear_solver;
  std::vector<std::string> warnings;
};

OptimizeResult optimize(const PoseGraph& graph, const OptimizerParams& params);
/// From `initial` (the graph's variables with other values, same order) instead of the graph's own values.
OptimizeResult optimize(const PoseGraph& graph, const std::vector<Variable>& initial, const OptimizerParams& params);

}  // namespace slamnav::backend
