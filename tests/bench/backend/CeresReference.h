// Reference solution with Ceres 2.1, the way its pose_graph_2d/3d examples
// pose the problem: same residuals and information weighting as ours
// (√Ω·e), automatic differentiation, LM with SPARSE_NORMAL_CHOLESKY
// (SuiteSparse), one thread, the same gauge (held variables constant).
#pragma once

#include <string>
#include <vector>

#include "slamnav/backend/PoseGraph.h"

namespace slamnav::bench {

struct ReferenceResult {
  std::vector<backend::Variable> values;
  int iterations = 0;
  double seconds = 0;  ///< problem construction + Solve
  std::string termination;
  bool finished = true;  ///< false when a time cap stopped it
};

ReferenceResult solveWithCeres(const backend::PoseGraph& graph, int max_iterations);

}  // namespace slamnav::bench
