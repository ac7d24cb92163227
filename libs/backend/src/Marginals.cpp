// Selected columns of H⁻¹ by sparse solves with unit right-hand sides.
#include "slamnav/backend/Marginals.h"

#include "slamnav/backend/Gauge.h"
#include "slamnav/backend/NormalEquations.h"

namespace slamnav::backend {

Eigen::MatrixXd MarginalCovariance::block(std::size_t i) const {
  const int d = (i + 1 < offsets.size() ? offsets[i + 1] : static_cast<int>(joint.rows())) - offsets[i];
  return joint.block(offsets[i], offsets[i], d, d);
}

MarginalCovariance covarianceFromFactorization(const PoseGraph& graph, const BlockHessian& system,
                                               const LinearSolver& solver, const std::vector<int>& vars) {
  MarginalCovariance out;
  int total = 0;
  for (int v : vars) {
    out.keys.push_back(graph.variables()[v].key);
    out.offsets.push_back(total);
    total += graph.variables()[v].dim();
  }
  out.joint.setZero(total, total);
  std::vector<std::pair<int, int>> cols;  // (system offset, joint offset) per free scalar
  for (std::size_t i = 0; i < vars.size(); ++i) {
    const int off = system.offset(vars[i]);
    if (off < 0) continue;
    for (int c = 0; c < graph.variables()[vars[i]].dim(); ++c) cols.push_back({off + c, out.offsets[i] + c});
  }
  if (cols.empty()) return out;
  Eigen::MatrixXd E = Eigen::MatrixXd::Zero(system.size(), static_cast<int>(cols.size()));
  for (std::size_t c = 0; c < cols.size(); ++c) E(cols[c].first, static_cast<int>(c)) = 1.0;
  const Eigen::MatrixXd X = solver.solve(E);
  for (std::size_t r = 0; r < cols.size(); ++r)
    for (std::size_t c = 0; c < cols.size(); ++c)
      out.joint(cols[r].second, cols[c].second) = X(cols[r].first, static_cast<int>(c));
  out.joint = 0.5 * (out.joint + out.joint.transpose()).eval();
  return out;
}

std::optional<MarginalCovariance> marginalCovariance(const PoseGraph& graph, const std::vector<Key>& keys) {
  std::vector<int> vars;
  int max_dim = 0;
  for (const Key& k : keys) {
    const int v = graph.indexOf(k);
    if (v < 0) throw GraphError("marginal covariance of unknown variable " + k.str());
    vars.push_back(v);
  }
  for (const auto& v : graph.variables()) max_dim = std::max(max_dim, v.dim());
  const Gauge gauge = chooseGauge(graph);
  BlockHessian system(graph, gauge.held);
  linearizeInto(graph, graph.variables(), system);
  auto solver = makeLinearSolver("auto", max_dim);
  solver->analyze(system.matrix());
  if (!solver->factorize(system.matrix())) return std::nullopt;
  return covarianceFromFactorization(graph, system, *solver, vars);
}

}  // namespace slamnav::backend
