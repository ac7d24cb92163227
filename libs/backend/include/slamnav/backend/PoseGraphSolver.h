// The whole batch solve as its steps: 1. pick the initial guess (the file's,
// spanning-tree chaining, chordal rotation-first, or the best of them),
// 2. optimise. Used by `slamnav optimize` and the benchmark.
#pragma once

#include <string>

#include "slamnav/backend/Optimizer.h"
#include "slamnav/config/Field.h"

namespace slamnav::backend {

struct InitParams {
  /// file | spanning_tree | chordal | auto. auto keeps the file's guess when it
  /// is already within the noise (χ² per residual dimension ≤ auto_keep_chi2_per_dim
  /// and no factor above auto_keep_max_factor_chi2), else takes the lower χ² of
  /// the file's guess and the chordal one.
  std::string initialization = "auto";
  double auto_keep_chi2_per_dim = 1.0;
  double auto_keep_max_factor_chi2 = 100.0;

  template <class V>
  void visit(V& v) {
    v.field("initialization", initialization, "file, spanning_tree, chordal or auto",
            config::Choices{{"file", "spanning_tree", "chordal", "auto"}});
    v.field("auto_keep_chi2_per_dim", auto_keep_chi2_per_dim,
            "auto: keep the file's guess when chi2 / residual dimensions is at most this", config::nonNegative());
    v.field("auto_keep_max_factor_chi2", auto_keep_max_factor_chi2,
            "auto: ... and no single factor's chi2 exceeds this", config::nonNegative());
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
