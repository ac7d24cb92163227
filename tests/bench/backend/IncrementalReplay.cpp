// Replay of a graph's edges in order through the incremental optimiser or a
// periodic batch re-solve.
#include "IncrementalReplay.h"

#include <algorithm>
#include <chrono>
#include <numeric>

#include "slamnav/backend/IncrementalOptimizer.h"
#include "slamnav/backend/Initialization.h"
#include "slamnav/backend/Optimizer.h"

namespace slamnav::bench {
namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

/// Calls add(var) for variables up to the highest of edge f, then edge(f), then step(); per-edge times.
template <class AddVar, class AddEdge, class Step>
void replay(const backend::PoseGraph& g, double cap_s, ReplayStats& s, AddVar addVar, AddEdge addEdge, Step step) {
  // Edges in the order a front end produces them: by their newest variable (file order among equals).
  std::vector<std::pair<int, std::size_t>> order;
  for (std::size_t f = 0; f < g.factors().size(); ++f) {
    const auto& vars = g.factorVariables(f);
    order.push_back({*std::max_element(vars.begin(), vars.end()), f});
  }
  std::stable_sort(order.begin(), order.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::size_t next = 0;
  for (std::size_t k = 0; k < order.size(); ++k) {
    const std::size_t f = order[k].second;
    const auto t0 = Clock::now();
    const auto& vars = g.factorVariables(f);
    const int top = *std::max_element(vars.begin(), vars.end());
    for (; next <= static_cast<std::size_t>(top); ++next) {
      backend::Variable v = g.variables()[next];
      v.fixed = v.fixed || next == 0;
      addVar(v);
    }
    addEdge(f);
    const bool solved = step(k + 1 == order.size());
    s.solves += solved ? 1 : 0;
    s.solved.push_back(solved ? 1 : 0);
    s.span.push_back(top - *std::min_element(vars.begin(), vars.end()));
    s.update_s.push_back(since(t0));
    s.total_s += s.update_s.back();
    ++s.updates;
    if (s.total_s > cap_s && k + 1 < order.size()) {
      s.finished = false;
      return;
    }
  }
}

}  // namespace

double ReplayStats::mean_ms() const { return updates ? 1e3 * total_s / static_cast<double>(updates) : 0; }
double ReplayStats::max_ms() const {
  return update_s.empty() ? 0 : 1e3 * *std::max_element(update_s.begin(), update_s.end());
}
double ReplayStats::percentile_ms(double p) const {
  if (update_s.empty()) return 0;
  std::vector<double> v = update_s;
  const std::size_t k = std::min(v.size() - 1, static_cast<std::size_t>(p * static_cast<double>(v.size())));
  std::nth_element(v.begin(), v.begin() + static_cast<long>(k), v.end());
  return 1e3 * v[k];
}
double ReplayStats::bucket_mean_ms(double from, double to) const {
  const auto a = static_cast<std::size_t>(from * static_cast<double>(update_s.size()));
  const auto b = static_cast<std::size_t>(to * static_cast<double>(update_s.size()));
  if (b <= a) return 0;
  return 1e3 * std::accumulate(update_s.begin() + static_cast<long>(a), update_s.begin() + static_cast<long>(b), 0.0) /
         static_cast<double>(b - a);
}

namespace {
template <class Value>
double solvedBucketMean(const ReplayStats& s, double from, double to, Value value) {
  const auto a = static_cast<std::size_t>(from * static_cast<double>(s.solved.size()));
  const auto b = static_cast<std::size_t>(to * static_cast<double>(s.solved.size()));
  double sum = 0;
  std::size_t n = 0;
  for (std::size_t k = a; k < b; ++k)
    if (s.solved[k]) {
      sum += value(k);
      ++n;
    }
  return n ? sum / static_cast<double>(n) : 0;
}
}  // namespace

double ReplayStats::bucket_columns(double from, double to) const {
  if (columns.size() != solved.size()) return 0;
  return solvedBucketMean(*this, from, to, [&](std::size_t k) { return columns[k]; });
}
double ReplayStats::bucket_span(double from, double to) const {
  return solvedBucketMean(*this, from, to, [&](std::size_t k) { return static_cast<double>(span[k]); });
}

ReplayStats replayIncremental(const backend::PoseGraph& g, const backend::IncrementalParams& params,
                              const std::string& label, double cap_s) {
  backend::IncrementalOptimizer opt(params);
  ReplayStats s;
  s.contender = label;
  replay(
      g, cap_s, s, [&](const backend::Variable& v) { opt.addVariable(v); },
      [&](std::size_t f) { opt.addFactor(g.factors()[f].factor, g.factors()[f].kernel); },
      [&](bool) {
        const backend::UpdateResult r = opt.update();
        s.eliminated += static_cast<double>(r.eliminated);
        s.back_substituted += static_cast<double>(r.back_substituted);
        s.columns.push_back(static_cast<double>(r.eliminated));
        s.cliques += static_cast<double>(r.cliques);
        s.timing.relinearize += r.timing.relinearize;
        s.timing.order += r.timing.order;
        s.timing.symbolic += r.timing.symbolic;
        s.timing.assemble += r.timing.assemble;
        s.timing.numeric += r.timing.numeric;
        s.timing.back_substitute += r.timing.back_substitute;
        s.timing.chi2 += r.timing.chi2;
        return r.solved;
      });
  s.chi2 = s.finished ? opt.chi2() : 0;
  return s;
}

ReplayStats replayBatchEvery(const backend::PoseGraph& g, int every, double cap_s) {
  backend::PoseGraph graph;
  ReplayStats s;
  s.contender = "batch LM every " + std::to_string(every) + " updates";
  std::size_t first_new = 0;
  int count = 0;
  replay(
      g, cap_s, s, [&](const backend::Variable& v) { graph.addVariable(v); },
      [&](std::size_t f) { graph.addFactor(g.factors()[f].factor, g.factors()[f].kernel); },
      [&](bool last) {
        // A new variable reached by one edge is placed by composition, as the incremental optimiser does.
        const std::size_t f = graph.factors().size() - 1;
        const auto& vars = graph.factorVariables(f);
        const int n = static_cast<int>(first_new);
        if (vars.size() == 2 && (vars[0] < n) != (vars[1] < n) && graph.variables().size() == first_new + 1) {
          const bool a_known = vars[0] < n;
          const int known = a_known ? vars[0] : vars[1], fresh = a_known ? vars[1] : vars[0];
          if (auto p = backend::predictAcross(*graph.factors()[f].factor, graph.variables()[known], a_known,
                                              graph.variables()[fresh]))
            graph.setValue(fresh, *p);
        }
        first_new = graph.variables().size();
        if (++count % every != 0 && !last) return false;
        const backend::OptimizeResult r = backend::optimize(graph, backend::OptimizerParams{});
        graph.setValues(r.values);
        return true;
      });
  s.chi2 = s.finished ? graph.chi2() : 0;
  return s;
}

}  // namespace slamnav::bench
