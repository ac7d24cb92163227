// Incremental updates: cached linearisations, partial re-linearisation,
// exact placement of odometry leaves, Gauss–Newton steps on H Δ = −g.
#include "slamnav/backend/IncrementalOptimizer.h"

#include <chrono>

#include "slamnav/backend/Gauge.h"
#include "slamnav/backend/Initialization.h"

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

IncrementalOptimizer::IncrementalOptimizer(IncrementalParams params) : params_(std::move(params)) {}
IncrementalOptimizer::~IncrementalOptimizer() = default;

void IncrementalOptimizer::addVariable(const Variable& v) {
  graph_.addVariable(v);
  lin_.push_back(v);
  delta_.push_back(Eigen::VectorXd::Zero(v.dim()));
  system_.reset();
}

void IncrementalOptimizer::addFactor(std::shared_ptr<const Factor> f, std::shared_ptr<const RobustKernel> kernel) {
  graph_.addFactor(std::move(f), std::move(kernel));
  cache_.emplace_back();
  weight_.push_back(1.0);
  system_.reset();
}

void IncrementalOptimizer::linearizeFactor(std::size_t f) {
  const auto& e = graph_.factors()[f];
  e.factor->linearize(graph_.refs(f, lin_), cache_[f]);
  const double s = cache_[f].r.dot(e.factor->information() * cache_[f].r);
  weight_[f] = e.kernel ? e.kernel->evaluate(s).weight : 1.0;
}

/// New variables each attached by exactly one new relative factor to an old
/// variable are placed by composition: the factor is then satisfied exactly
/// and no other estimate changes. Returns false when a solve is needed.
bool IncrementalOptimizer::placeLeaves() {
  const std::size_t nf = graph_.factors().size(), nv = graph_.variables().size();
  if (first_new_factor_ == nf) return first_new_var_ == nv;
  std::vector<int> attach(nv - first_new_var_, 0);
  for (std::size_t f = first_new_factor_; f < nf; ++f) {
    const auto& vars = graph_.factorVariables(f);
    if (vars.size() != 2) return false;
    const bool a_new = vars[0] >= static_cast<int>(first_new_var_), b_new = vars[1] >= static_cast<int>(first_new_var_);
    if (a_new == b_new) return false;
    if (++attach[(a_new ? vars[0] : vars[1]) - first_new_var_] > 1) return false;
  }
  for (int n : attach)
    if (n != 1) return false;
  std::vector<Variable> values = graph_.variables();
  for (std::size_t f = first_new_factor_; f < nf; ++f) {
    const auto& vars = graph_.factorVariables(f);
    const bool a_known = vars[0] < static_cast<int>(first_new_var_);
    const int known = a_known ? vars[0] : vars[1], fresh = a_known ? vars[1] : vars[0];
    auto placed = predictAcross(*graph_.factors()[f].factor, values[known], a_known, values[fresh]);
    if (!placed) return false;
    values[fresh] = *placed;
  }
  graph_.setValues(values);
  for (std::size_t v = first_new_var_; v < nv; ++v) lin_[v] = values[v];
  // The new factors are linearised at lin_ of the old variable, where their residual is not 0
  // when that variable has a pending Δ; they are (re)linearised with the next solve.
  return true;
}

std::size_t IncrementalOptimizer::relinearize(bool all) {
  std::vector<bool> moved(lin_.size(), all);
  for (std::size_t v = 0; v < lin_.size(); ++v) {
    if (!all && (delta_[v].size() == 0 || delta_[v].cwiseAbs().maxCoeff() <= params_.relinearize_threshold)) continue;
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

bool IncrementalOptimizer::solveStep(UpdateResult& result) {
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
  std::vector<Variable> values = graph_.variables();
  for (std::size_t v = 0; v < values.size(); ++v) {
    const int off = H.offset(static_cast<int>(v));
    if (off < 0) continue;
    delta_[v] = d.segment(off, values[v].dim());
    Variable x = lin_[v];
    x.retract(delta_[v].data());
    values[v] = x;
  }
  graph_.setValues(values);
  ++result.iterations;
  return true;
}

UpdateResult IncrementalOptimizer::update() {
  const auto t0 = std::chrono::steady_clock::now();
  UpdateResult result;
  const std::vector<Variable> before = graph_.variables();
  if (!placeLeaves()) {
    result.solved = true;
    const bool all = params_.full_relinearize_every > 0 && (++solves_ % params_.full_relinearize_every) == 0;
    result.relinearized = relinearize(all);
    for (int it = 0; it < params_.max_iterations_per_update; ++it) {
      if (it > 0) {
        const std::size_t n = relinearize(false);
        if (n == 0) break;
        result.relinearized += n;
      }
      if (!solveStep(result)) {
        result.failed = true;
        graph_.setValues(before);
        break;
      }
    }
    result.chi2 = graph_.chi2();
  }
  first_new_var_ = graph_.variables().size();
  first_new_factor_ = graph_.factors().size();
  for (std::size_t v = 0; v < before.size(); ++v)
    if (graph_.variables()[v].distance(before[v]) > params_.move_threshold) result.moved.push_back(before[v].key);
  for (std::size_t v = before.size(); v < graph_.variables().size(); ++v) result.moved.push_back(graph_.variables()[v].key);
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

std::optional<MarginalCovariance> IncrementalOptimizer::marginalCovariance(const std::vector<Key>& keys) {
  std::vector<int> vars;
  for (const Key& k : keys) {
    const int v = graph_.indexOf(k);
    if (v < 0) throw GraphError("marginal covariance of unknown variable " + k.str());
    vars.push_back(v);
  }
  if (!system_ || !system_->factorized) {
    relinearize(false);
    UpdateResult scratch;
    if (!solveStep(scratch)) return std::nullopt;
  }
  return covarianceFromFactorization(graph_, system_->hessian, *system_->solver, vars);
}

}  // namespace slamnav::backend
