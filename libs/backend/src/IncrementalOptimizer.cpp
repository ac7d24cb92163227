// Incremental updates: cached linearisations, partial re-linearisation, exact
// placement of odometry leaves, and (factorization = partial) a Cholesky factor
// kept between updates of which only the affected part is re-eliminated.
#include "slamnav/backend/IncrementalOptimizer.h"

#include <chrono>

#include "IncrementalSystem.h"
#include "slamnav/backend/Initialization.h"

namespace slamnav::backend {

IncrementalOptimizer::IncrementalOptimizer(IncrementalParams params) : params_(std::move(params)) {}
IncrementalOptimizer::~IncrementalOptimizer() = default;

int IncrementalOptimizer::Components::find(int v) {
  while (parent[v] != v) v = parent[v] = parent[parent[v]];
  return v;
}

void IncrementalOptimizer::addVariable(const Variable& v) {
  graph_.addVariable(v);
  lin_.push_back(v);
  delta_.push_back(Eigen::VectorXd::Zero(v.dim()));
  var_factors_.emplace_back();
  const int index = static_cast<int>(lin_.size()) - 1;
  components_.parent.push_back(index);
  components_.gauge.push_back(-1);
  components_.anchored.push_back(v.fixed ? 1 : 0);
  is_candidate_.push_back(0);
  mark_.push_back(0);
  system_.reset();
}

void IncrementalOptimizer::addFactor(std::shared_ptr<const Factor> f, std::shared_ptr<const RobustKernel> kernel) {
  const std::size_t index = graph_.addFactor(std::move(f), std::move(kernel));
  cache_.emplace_back();
  weight_.push_back(1.0);
  factor_chi2_.push_back(0.0);
  fmark_.push_back(0);
  for (int v : graph_.factorVariables(index)) var_factors_[v].push_back(static_cast<int>(index));
  system_.reset();
}

void IncrementalOptimizer::linearizeFactor(std::size_t f) {
  const auto& e = graph_.factors()[f];
  e.factor->linearize(graph_.refs(f, lin_), cache_[f]);
  const double s = quadraticForm(e.factor->information(), cache_[f].r);
  weight_[f] = e.kernel ? e.kernel->evaluate(s).weight : 1.0;
}

void IncrementalOptimizer::setEstimate(int v, const Variable& x, Before& before) {
  if (before.seen.size() < lin_.size()) before.seen.resize(lin_.size(), 0);
  if (!before.seen[v]) {
    before.seen[v] = 1;
    before.vars.push_back(v);
    before.values.push_back(graph_.variables()[v]);
  }
  graph_.setValue(v, x);
}

/// χ² of the factors of `vars` at the current estimates, and the running total.
void IncrementalOptimizer::updateChi2(const std::vector<int>& vars) {
  ++stamp_;
  for (int v : vars)
    for (int f : var_factors_[v]) {
      if (fmark_[f] == stamp_) continue;
      fmark_[f] = stamp_;
      const double c = graph_.factors()[f].factor->chi2(graph_.refs(f, graph_.variables()));
      chi2_sum_ += c - factor_chi2_[f];
      factor_chi2_[f] = c;
    }
}

/// New variables each attached by exactly one new relative factor to an old
/// variable are placed by composition: the factor is then satisfied exactly
/// and no other estimate changes. Returns false when a solve is needed.
bool IncrementalOptimizer::placeLeaves(Before& before) {
  const std::size_t nf = graph_.factors().size(), nv = graph_.variables().size();
  if (first_new_factor_ == nf) return first_new_var_ == nv;
  if (chol_vars_ > first_new_var_) return false;  // already in the factor (marginalCovariance), keep its linearisation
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
  std::vector<std::pair<int, Variable>> placed;
  for (std::size_t f = first_new_factor_; f < nf; ++f) {
    const auto& vars = graph_.factorVariables(f);
    const bool a_known = vars[0] < static_cast<int>(first_new_var_);
    const int known = a_known ? vars[0] : vars[1], fresh = a_known ? vars[1] : vars[0];
    const Variable& base = known >= static_cast<int>(first_new_var_) ? placed.back().second : graph_.variables()[known];
    auto p = predictAcross(*graph_.factors()[f].factor, base, a_known, graph_.variables()[fresh]);
    if (!p) return false;
    placed.push_back({fresh, *p});
  }
  std::vector<int> vars;
  for (const auto& [v, x] : placed) {
    setEstimate(v, x, before);
    lin_[v] = x;
    vars.push_back(v);
  }
  // The new factors are linearised at lin_ of the old variable, where their residual is not 0
  // when that variable has a pending Δ; they are (re)linearised with the next solve.
  updateChi2(vars);
  return true;
}

UpdateResult IncrementalOptimizer::update() {
  const auto t0 = std::chrono::steady_clock::now();
  Before before;
  const std::size_t old_vars = first_new_var_;
  UpdateResult result;
  if (params_.factorization == "full") {
    result = updateFull(before);
  } else if (const bool nothing_new = first_new_factor_ == graph_.factors().size() && first_new_var_ == lin_.size();
             !placeLeaves(before) || (nothing_new && hasPending())) {
    // (pending re-linearisations wait for the next solve; an update() with nothing new works them off)
    result.solved = true;
    const bool slice = params_.full_relinearize_every > 0;
    for (int it = 0; it < params_.max_iterations_per_update; ++it) {
      std::size_t count = 0;
      auto tp = std::chrono::steady_clock::now();
      const std::vector<int> changed = relinearizePartial(slice && it == 0, true, count);
      const auto seconds = [&tp] {
        const auto now = std::chrono::steady_clock::now();
        const double s = std::chrono::duration<double>(now - tp).count();
        tp = now;
        return s;
      };
      result.timing.relinearize += seconds();
      if (it > 0 && count == 0) break;
      result.relinearized += count;
      const bool ok = refactor(changed, false);
      const double refactor_s = seconds();
      if (chol_) {
        const CholeskyStats& st = chol_->stats();
        result.timing.order += st.order_s;
        result.timing.symbolic += st.symbolic_s;
        result.timing.assemble += st.assemble_s;
        result.timing.numeric += std::max(0.0, refactor_s - st.order_s - st.symbolic_s - st.assemble_s);
        result.cliques += st.cliques;
      }
      if (!ok) {
        result.failed = true;
        rebuild_ = true;
        for (std::size_t i = 0; i < before.vars.size(); ++i) graph_.setValue(before.vars[i], before.values[i]);
        for (int v : before.vars) {  // back to a consistent lin ⊞ Δ
          lin_[v] = graph_.variables()[v];
          delta_[v].setZero();
        }
        updateChi2(before.vars);
        before.vars.clear();
        break;
      }
      backSubstitute(before, result);
      ++result.iterations;
    }
    result.chi2 = chi2_sum_;
  }
  for (std::size_t i = 0; i < before.vars.size(); ++i)
    if (static_cast<std::size_t>(before.vars[i]) < old_vars &&
        graph_.variables()[before.vars[i]].distance(before.values[i]) > params_.move_threshold)
      result.moved.push_back(graph_.variables()[before.vars[i]].key);
  for (std::size_t v = old_vars; v < graph_.variables().size(); ++v) result.moved.push_back(graph_.variables()[v].key);
  for (int v : relinearized_log_) result.relinearized_variables.push_back(graph_.variables()[v].key);
  relinearized_log_.clear();
  if (params_.factorization != "full") {
    ++stamp_;
    for (const auto* list : {&deferred_, &candidates_})
      for (int v : *list)
        if (mark_[v] != stamp_ && overThreshold(v)) {
          mark_[v] = stamp_;
          result.pending.push_back(graph_.variables()[v].key);
        }
  }
  first_new_var_ = graph_.variables().size();
  first_new_factor_ = graph_.factors().size();
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

bool IncrementalOptimizer::overThreshold(int v) const {
  return delta_[v].size() > 0 && delta_[v].cwiseAbs().maxCoeff() > params_.relinearize_threshold;
}

bool IncrementalOptimizer::hasPending() const {
  for (const auto* list : {&deferred_, &candidates_})
    for (int v : *list)
      if (overThreshold(v)) return true;
  return false;
}

std::optional<MarginalCovariance> IncrementalOptimizer::marginalCovariance(const std::vector<Key>& keys) {
  std::vector<int> vars;
  for (const Key& k : keys) {
    const int v = graph_.indexOf(k);
    if (v < 0) throw GraphError("marginal covariance of unknown variable " + k.str());
    vars.push_back(v);
  }
  if (params_.factorization == "full") {
    if (!system_ || !system_->factorized) {
      relinearize(false);
      Before before;
      UpdateResult scratch;
      if (!solveStep(before, scratch)) return std::nullopt;
      updateChi2(before.vars);
    }
    return covarianceFromFactorization(graph_, system_->hessian, *system_->solver, vars);
  }
  if (rebuild_ || chol_vars_ < lin_.size() || chol_factors_ < cache_.size()) {
    // Bring the new factors into the factor; the estimates follow at the next update().
    std::size_t count = 0;
    if (!refactor(relinearizePartial(false, false, count), false)) {
      rebuild_ = true;
      return std::nullopt;
    }
  }
  MarginalCovariance out;
  int total = 0;
  for (int v : vars) {
    out.keys.push_back(graph_.variables()[v].key);
    out.offsets.push_back(total);
    total += graph_.variables()[v].dim();
  }
  out.joint = chol_->covariance(vars);
  return out;
}

}  // namespace slamnav::backend
