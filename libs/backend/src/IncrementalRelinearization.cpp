// Which variables an incremental update re-linearises (iSAM2's fluid
// re-linearisation, Kaess et al. IJRR 2012 Alg. 5, plus seed 000 §2.4's
// periodic full re-linearisation spread over several updates):
//  - every variable whose Δ exceeds relinearize_threshold, largest first;
//  - then the next slice of ⌈n / full_relinearize_every⌉ variables (by index,
//    wrapping round) whose Δ exceeds a tenth of relinearize_threshold
//    (kPeriodicFraction; re-linearising a variable at a smaller Δ
//    changes its Jacobians by less than the noise but forces its columns and
//    their path to the root to be re-eliminated, which made the slice the
//    largest cost of an update and grow with n) and wildfire_threshold (below it
//    re-linearising changes nothing that back-substitution would propagate), so that every variable is
//    re-linearised once per full_relinearize_every solving updates without the
//    spike of re-linearising everything at once;
//  - with max_update_columns (factorization = partial) a variable is taken only
//    while the columns to re-eliminate (its factors' variables and their
//    elimination-tree ancestors, on top of those the new factors force) stay
//    within the budget; the others wait for the next update (at least one is
//    taken per update, so deferred work always drains).
#include <algorithm>

#include "slamnav/backend/IncrementalOptimizer.h"

namespace slamnav::backend {

namespace {
constexpr double kPeriodicFraction = 0.1;  ///< the periodic slice's |Δ| gate, as a fraction of relinearize_threshold
}  // namespace

/// Marks v and its elimination-tree ancestors as re-eliminated in this update
/// (tentatively: tentative_ lists them until accepted or rolled back); returns
/// how many were not marked yet.
std::size_t IncrementalOptimizer::climb(int v) {
  std::size_t added = 0;
  const int known = static_cast<int>(chol_->size());
  while (v >= 0 && cmark_[v] != cstamp_) {
    if (v < known && chol_->held(v)) break;
    cmark_[v] = cstamp_;
    tentative_.push_back(v);
    ++added;
    v = v < known ? chol_->parent(v) : -1;  // a variable new to the factor has no ancestors yet
  }
  return added;
}

std::vector<int> IncrementalOptimizer::selectRelinearization(bool slice, bool budget) {
  const std::size_t nv = lin_.size();
  std::vector<char> state(nv, 0);  // 1: considered, 2: chosen
  std::vector<std::pair<double, int>> wanted;
  auto consider = [&](int v) {
    if (state[v]) return;
    state[v] = 1;
    if (overThreshold(v)) wanted.push_back({delta_[v].cwiseAbs().maxCoeff(), v});
  };
  if (params_.factorization == "full") {
    for (std::size_t v = 0; v < nv; ++v) consider(static_cast<int>(v));
  } else {
    for (int v : deferred_) consider(v);
    for (int v : candidates_) {
      consider(v);
      is_candidate_[v] = 0;
    }
    candidates_.clear();
  }
  deferred_.clear();
  std::sort(wanted.begin(), wanted.end(), [](const auto& a, const auto& b) {
    return a.first > b.first || (a.first == b.first && a.second < b.second);
  });
  budget = budget && params_.max_update_columns > 0 && chol_ && !rebuild_ && params_.factorization != "full";
  const auto limit = static_cast<std::size_t>(params_.max_update_columns);
  std::size_t used = 0;
  if (budget) {  // the columns the new factors and variables force
    ++cstamp_;
    cmark_.resize(nv, 0);
    tentative_.clear();
    for (std::size_t f = chol_factors_; f < cache_.size(); ++f)
      for (int v : graph_.factorVariables(f)) used += climb(v);
    for (std::size_t v = chol_vars_; v < nv; ++v) used += climb(static_cast<int>(v));
    tentative_.clear();
  }
  // Columns re-eliminated when v is re-linearised: every variable of its factors changes its H column.
  auto fits = [&](int v, bool force) {
    if (!budget) return true;
    std::size_t cost = climb(v);
    for (int f : var_factors_[v])
      for (int u : graph_.factorVariables(f)) cost += climb(u);
    if (force || used + cost <= limit) {
      used += cost;
      tentative_.clear();
      return true;
    }
    for (int u : tentative_) cmark_[u] = cstamp_ - 1;
    tentative_.clear();
    return false;
  };
  std::vector<int> out;
  for (const auto& [d, v] : wanted) {
    if (!fits(v, out.empty())) {
      deferred_.push_back(v);
      continue;
    }
    out.push_back(v);
    state[v] = 2;
  }
  if (slice && params_.full_relinearize_every > 0 && nv > 0) {
    const std::size_t every = static_cast<std::size_t>(params_.full_relinearize_every);
    const std::size_t n = (nv + every - 1) / every;
    // factorization = column is session 3's update as it was: the slice gated at wildfire_threshold only.
    const double fraction = params_.factorization == "column" ? 0.0 : kPeriodicFraction;
    const double gate = std::max(params_.wildfire_threshold, fraction * params_.relinearize_threshold);
    for (std::size_t k = 0; k < n; ++k) {
      if (slice_cursor_ >= nv) slice_cursor_ = 0;
      const int v = static_cast<int>(slice_cursor_);
      if (state[v] != 2 && delta_[v].size() > 0 && delta_[v].cwiseAbs().maxCoeff() > gate) {
        if (!fits(v, false)) break;  // resume here at the next update
        out.push_back(v);
        state[v] = 2;
      }
      ++slice_cursor_;
    }
  }
  for (int v : out) relinearized_log_.push_back(v);
  return out;
}

}  // namespace slamnav::backend
