// factorization = full: every solving update rebuilds H from the cached
// linearisations and re-factorises the whole system (re-ordering it when the
// structure changed). Kept as the reference the partial mode is measured against.
#include "IncrementalSystem.h"

namespace slamnav::backend {


std::size_t IncrementalOptimizer::relinearize(bool slice) {
  std::vector<bool> moved(lin_.size(), false);
  for (int v : selectRelinearization(slice, false)) {
    moved[v] = true;
    lin_[v] = graph_.variables()[v];
    delta_[v].setZero();
  }
  std::size_t count = 0;
  for (std::size_t f = 0; f < graph_.factors().size(); ++f) {
    bool redo = f >= first_new_factor_ || cache_[f].r.size() == 0;
    for (int v : graph_.factorVariables(f)) redo = redo || moved[v];
    if (!redo) continue;
    linearizeFactor(f);
    ++count;
  }
  return count;
}

bool IncrementalOptimizer::solveStep(Before& before, UpdateResult& result) {
  if (!system_) {
    int max_dim = 0;
    for (const auto& v : graph_.variables()) max_dim = std::max(max_dim, v.dim());
    system_ = std::make_unique<System>(graph_, chooseGauge(graph_), params_.linear_solver, max_dim);
  }
  BlockHessian& H = system_->hessian;
  H.setZero();
  for (std::size_t f = 0; f < graph_.factors().size(); ++f)
    H.add(f, cache_[f], graph_.factors()[f].factor->information(), weight_[f]);
  system_->factorized = system_->solver->factorize(H.matrix());
  if (!system_->factorized) return false;
  const Eigen::VectorXd d = system_->solver->solve(Eigen::VectorXd(-H.gradient()));
  if (!d.allFinite()) return false;
  for (std::size_t v = 0; v < lin_.size(); ++v) {
    const int off = H.offset(static_cast<int>(v));
    if (off < 0) continue;
    delta_[v] = d.segment(off, lin_[v].dim());
    Variable x = lin_[v];
    x.retract(delta_[v].data());
    setEstimate(static_cast<int>(v), x, before);
  }
  ++result.iterations;
  return true;
}

UpdateResult IncrementalOptimizer::updateFull(Before& before) {
  UpdateResult result;
  if (placeLeaves(before)) return result;
  result.solved = true;
  result.relinearized = relinearize(params_.full_relinearize_every > 0);
  for (int it = 0; it < params_.max_iterations_per_update; ++it) {
    if (it > 0) {
      const std::size_t n = relinearize(false);
      if (n == 0) break;
      result.relinearized += n;
    }
    if (!solveStep(before, result)) {
      result.failed = true;
      for (std::size_t i = 0; i < before.vars.size(); ++i) graph_.setValue(before.vars[i], before.values[i]);
      break;
    }
  }
  result.chi2 = graph_.chi2();
  return result;
}

}  // namespace slamnav::backend
