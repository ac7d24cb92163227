// Cost evaluation, linearisation and steps shared by batch, incremental and marginals.
#include "slamnav/backend/NormalEquations.h"

namespace slamnav::backend {

Cost evaluateCost(const PoseGraph& graph, const std::vector<Variable>& values) {
  Cost c;
  for (std::size_t f = 0; f < graph.factors().size(); ++f) {
    const auto& e = graph.factors()[f];
    const double s = e.factor->chi2(graph.refs(f, values));
    c.chi2 += s;
    c.robust += e.kernel ? e.kernel->evaluate(s).rho : s;
  }
  return c;
}

Cost linearizeInto(const PoseGraph& graph, const std::vector<Variable>& values, BlockHessian& system) {
  system.setZero();
  Cost c;
  Linearization lin;
  for (std::size_t f = 0; f < graph.factors().size(); ++f) {
    const auto& e = graph.factors()[f];
    e.factor->linearize(graph.refs(f, values), lin);
    const double s = quadraticForm(e.factor->information(), lin.r);
    const RobustValue rv = e.kernel ? e.kernel->evaluate(s) : RobustValue{s, 1.0};
    c.chi2 += s;
    c.robust += rv.rho;
    system.add(f, lin, e.factor->information(), rv.weight);
  }
  return c;
}

std::vector<Variable> applyStep(const std::vector<Variable>& values, const BlockHessian& system,
                                const Eigen::VectorXd& delta) {
  std::vector<Variable> out = values;
  for (std::size_t v = 0; v < out.size(); ++v)
    if (system.offset(static_cast<int>(v)) >= 0) out[v].retract(delta.data() + system.offset(static_cast<int>(v)));
  return out;
}

double parameterNorm(const std::vector<Variable>& values) {
  double sq = 0;
  for (const auto& v : values) {
    switch (v.kind) {
      case VariableKind::Se2: sq += v.se2.squaredNorm(); break;
      case VariableKind::Se3: sq += v.t.squaredNorm() + v.q.coeffs().squaredNorm(); break;
      case VariableKind::Euclidean: sq += v.vec.squaredNorm(); break;
    }
  }
  return std::sqrt(sq);
}

}  // namespace slamnav::backend
