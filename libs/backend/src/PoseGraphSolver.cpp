// Initial guess selection followed by the batch optimisation.
#include "slamnav/backend/PoseGraphSolver.h"

#include <chrono>

#include "slamnav/backend/Initialization.h"

namespace slamnav::backend {
namespace {

/// The guess is already within the noise: low χ² per residual dimension and no outlying factor.
/// `chi2` gets the guess's χ².
bool guessWithinNoise(const PoseGraph& graph, const InitParams& init, double& chi2) {
  double worst = 0, dims = 0;
  chi2 = 0;
  for (std::size_t f = 0; f < graph.factors().size(); ++f) {
    const double s = graph.factors()[f].factor->chi2(graph.refs(f, graph.variables()));
    chi2 += s;
    worst = std::max(worst, s);
    dims += graph.factors()[f].factor->dim();
  }
  return dims > 0 && chi2 <= init.auto_keep_chi2_per_dim * dims && worst <= init.auto_keep_max_factor_chi2;
}

}  // namespace

SolveReport solvePoseGraph(const PoseGraph& graph, const InitParams& init, const OptimizerParams& params) {
  const auto t0 = std::chrono::steady_clock::now();
  SolveReport report;
  report.initialization = init.initialization;
  const bool keep = guessWithinNoise(graph, init, report.file_chi2);
  std::vector<Variable> start;  // empty: the graph's own values
  if (init.initialization == "spanning_tree") {
    start = spanningTreeInit(graph);
  } else if (init.initialization == "auto" && keep) {
    report.initialization = "file";
  } else if (init.initialization == "chordal" || init.initialization == "auto") {
    std::vector<Variable> chordal = chordalInit(graph);
    const bool better = graph.chi2(chordal) < report.file_chi2;
    if (init.initialization == "chordal" || better) start = std::move(chordal);
    if (init.initialization == "auto") report.initialization = better ? "chordal" : "file";
  }
  report.init_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  report.result = start.empty() ? optimize(graph, params) : optimize(graph, start, params);
  report.result.seconds += report.init_seconds;
  return report;
}

}  // namespace slamnav::backend
