// factorization = partial: the IncrementalOptimizer steps that keep the
// Cholesky factor between updates — which factors to re-linearise, which
// columns changed, gauge bookkeeping as components merge, H columns assembled
// from the cached factor linearisations, and Δ → estimates.
#include <algorithm>
#include <chrono>

#include "slamnav/backend/Gauge.h"
#include "slamnav/backend/IncrementalOptimizer.h"

namespace slamnav::backend {

/// Re-linearises the factors of the variables selectRelinearization() picks
/// and the new factors; returns the variables whose H column or gradient
/// changed (the new ones included).
std::vector<int> IncrementalOptimizer::relinearizePartial(bool slice, bool budget, std::size_t& count) {
  const std::size_t nv = lin_.size(), nf = cache_.size();
  const std::vector<int> relin = selectRelinearization(slice, budget);
  std::vector<int> changed;
  ++stamp_;
  auto markVar = [&](int v) {
    if (mark_[v] == stamp_) return;
    mark_[v] = stamp_;
    changed.push_back(v);
  };
  std::vector<int> factors;
  auto markFactor = [&](int f) {
    if (fmark_[f] == stamp_) return;
    fmark_[f] = stamp_;
    factors.push_back(f);
  };
  for (int v : relin) {
    lin_[v] = graph_.variables()[v];
    delta_[v].setZero();
    for (int f : var_factors_[v]) markFactor(f);
  }
  for (std::size_t f = chol_factors_; f < nf; ++f) markFactor(static_cast<int>(f));
  for (int f : factors) {
    linearizeFactor(f);
    for (int v : graph_.factorVariables(f)) markVar(v);
  }
  for (std::size_t v = chol_vars_; v < nv; ++v) markVar(static_cast<int>(v));
  count = factors.size();
  return changed;
}

/// Merges the components joined by the new factors and picks a gauge variable
/// for each new unanchored component. true when a gauge variable held so far
/// must be released (its component got anchored or merged): the factor is then rebuilt.
bool IncrementalOptimizer::mergeNewComponents() {
  Components& c = components_;
  bool conflict = false;
  for (std::size_t f = chol_factors_; f < cache_.size(); ++f) {
    const auto& vars = graph_.factorVariables(f);
    if (vars.size() == 1) {
      const int r = c.find(vars[0]);
      conflict = conflict || c.gauge[r] >= 0;
      c.anchored[r] = 1;
      continue;
    }
    for (std::size_t k = 1; k < vars.size(); ++k) {
      const int a = c.find(vars[0]), b = c.find(vars[k]);
      if (a == b) continue;
      conflict = conflict || (c.gauge[a] >= 0 && (c.gauge[b] >= 0 || c.anchored[b])) ||
                 (c.gauge[b] >= 0 && c.anchored[a]);
      c.parent[b] = a;
      c.anchored[a] = c.anchored[a] || c.anchored[b];
      if (c.gauge[a] < 0) c.gauge[a] = c.gauge[b];
    }
  }
  for (std::size_t v = chol_vars_; v < lin_.size(); ++v) {
    const int r = c.find(static_cast<int>(v));
    if (!c.anchored[r] && c.gauge[r] < 0) c.gauge[r] = static_cast<int>(v);
  }
  return conflict;
}

/// A new factor from scratch, gauge chosen as the batch optimiser does.
void IncrementalOptimizer::rebuildCholesky() {
  const Gauge gauge = chooseGauge(graph_);
  Components& c = components_;
  const int nv = static_cast<int>(lin_.size());
  for (int v = 0; v < nv; ++v) {
    c.parent[v] = v;
    c.gauge[v] = -1;
    c.anchored[v] = graph_.variables()[v].fixed ? 1 : 0;
  }
  chol_factors_ = 0;
  chol_vars_ = lin_.size();
  mergeNewComponents();
  for (int v = 0; v < nv; ++v) {
    const int r = c.find(v);
    c.gauge[r] = -1;
  }
  for (int v = 0; v < nv; ++v)
    if (gauge.held[v] && !graph_.variables()[v].fixed) c.gauge[c.find(v)] = v;
  chol_ = std::make_unique<IncrementalCholesky>(params_.factorization == "column" ? EliminationMode::Columns
                                                                                : EliminationMode::Cliques);
  for (int v = 0; v < nv; ++v) chol_->addVariable(lin_[v].dim(), gauge.held[v]);
  for (std::size_t f = 0; f < cache_.size(); ++f) {
    const auto& vars = graph_.factorVariables(f);
    for (int a : vars)
      for (int b : vars) chol_->addEdge(a, b);
  }
}

bool IncrementalOptimizer::refactor(const std::vector<int>& changed, bool all) {
  std::vector<int> last;
  for (std::size_t f = chol_factors_; f < cache_.size(); ++f)
    for (int v : graph_.factorVariables(f)) last.push_back(v);
  for (std::size_t v = chol_vars_; v < lin_.size(); ++v) last.push_back(static_cast<int>(v));
  const std::size_t old_vars = chol_vars_;
  const bool rebuild = rebuild_ || !chol_ || mergeNewComponents();
  if (rebuild) {
    rebuildCholesky();
  } else {
    for (std::size_t v = old_vars; v < lin_.size(); ++v) {
      const int r = components_.find(static_cast<int>(v));
      chol_->addVariable(lin_[v].dim(), graph_.variables()[v].fixed || components_.gauge[r] == static_cast<int>(v));
    }
    for (std::size_t f = chol_factors_; f < cache_.size(); ++f) {
      const auto& vars = graph_.factorVariables(f);
      for (int a : vars)
        for (int b : vars) chol_->addEdge(a, b);
    }
  }
  chol_vars_ = lin_.size();
  chol_factors_ = cache_.size();
  rebuild_ = false;
  const auto assemble = [this](int j, ColumnAccumulator& acc) { assembleColumn(j, acc); };
  const bool ok = rebuild || all ? chol_->updateAll(last, assemble) : chol_->update(changed, last, assemble);
  if (!ok) rebuild_ = true;
  return ok;
}

namespace {

/// Factor f's share of column j (key index k of f): H(a, j) += J_aᵀ W J_j, b_j −= J_jᵀ W r; R = factor and variable dimension.
template <int R>
void addColumnFixed(const Linearization& L, const Information& omega_dyn, double w, std::size_t k,
                    const std::vector<int>& vars, ColumnAccumulator& acc, double* b) {
  using M = Eigen::Matrix<double, R, R>;
  const M W = w * omega_dyn * M(L.J[k]);
  Eigen::Map<Eigen::Matrix<double, R, 1>>(b).noalias() -= W.transpose() * Eigen::Matrix<double, R, 1>(L.r);
  for (std::size_t a = 0; a < vars.size(); ++a)
    if (double* p = acc.block(vars[a])) Eigen::Map<M>(p).noalias() += M(L.J[a]).transpose() * W;
}

}  // namespace

/// Column j of H = Σ Jᵀ w Ω J and b_j = −Σ J_jᵀ w Ω r over the factors of j, at their cached linearisation.
void IncrementalOptimizer::assembleColumn(int j, ColumnAccumulator& acc) const {
  const int dj = lin_[j].dim();
  Eigen::Map<Eigen::VectorXd> b(acc.rhs(), dj);
  for (int f : var_factors_[j]) {
    const auto& vars = graph_.factorVariables(f);
    const auto k = static_cast<std::size_t>(std::find(vars.begin(), vars.end(), j) - vars.begin());
    const Information& info = graph_.factors()[f].factor->information();
    const Linearization& L = cache_[f];
    bool uniform = true;
    for (int v : vars) uniform = uniform && lin_[v].dim() == info.rows();
    if (uniform && info.rows() == 3) {
      addColumnFixed<3>(L, info, weight_[f], k, vars, acc, acc.rhs());
      continue;
    }
    if (uniform && info.rows() == 6) {
      addColumnFixed<6>(L, info, weight_[f], k, vars, acc, acc.rhs());
      continue;
    }
    const JacobianBlock W = weight_[f] * (info * L.J[k]);
    b.noalias() -= W.transpose() * L.r;
    for (std::size_t a = 0; a < vars.size(); ++a) {
      double* p = acc.block(vars[a]);
      if (!p) continue;
      Eigen::Map<Eigen::MatrixXd>(p, lin_[vars[a]].dim(), dj).noalias() += L.J[a].transpose() * W;
    }
  }
}

void IncrementalOptimizer::backSubstitute(Before& before, UpdateResult& result) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<int> solved = chol_->backSubstitute(delta_, params_.wildfire_threshold);
  for (int v : solved) {
    Variable x = lin_[v];
    x.retract(delta_[v].data());
    setEstimate(v, x, before);
    if (!is_candidate_[v]) {
      is_candidate_[v] = 1;
      candidates_.push_back(v);
    }
  }
  const auto t1 = std::chrono::steady_clock::now();
  updateChi2(solved);
  result.timing.back_substitute += std::chrono::duration<double>(t1 - t0).count();
  result.timing.chi2 += std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
  result.eliminated += chol_->stats().columns;
  result.back_substituted += solved.size();
}

}  // namespace slamnav::backend
