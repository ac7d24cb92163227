// The whole batch solve as its steps: 1. pick the initial guess (the file's,
// spanning-tree chaining, chordal rotation-first, or the best of them),
// 2. optimise. Used by `slamnav optimize` and the benchmark.
#pragma once

#include <string>

#include "slamnav/backend/Optimizer.h"
#include "slamnav/config/Field.h"

namespace slamnav::backend {

struct InitParams {
  /// file | spanning_tree | chordal | auto (the lowest χ² of file and chordal)
  std::string initialization = "auto";

  template <class V>
  void visit(V& v) {
    v.field("initialization", initialization, "file, spanning_tree, chordal or auto",
            config::Choices{{"file", "spanning_tree", "chordal", "auto"}});
  }
  void validate() const {}
};

struct SolveReport {
  std::string initialization;  ///< the guess actually used
  double file_chi2 = 0;        ///< χ² of the graph's own values
  double init_seconds = 0;
  OptimizeResult result;       ///< initial_chi2 is that of the guess used
};

SolveReport solvePoseGraph(const PoseGraph& graph, const InitParams& init, const OptimizerParams& params);

}  // namespace slamnav::backend
