// Connected components by union–find, and one anchor per unanchored component.
#include "slamnav/backend/Gauge.h"

#include <numeric>

namespace slamnav::backend {
namespace {

int findRoot(std::vector<int>& parent, int x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

}  // namespace

Gauge chooseGauge(const PoseGraph& graph) {
  const int n = static_cast<int>(graph.variables().size());
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  std::vector<bool> anchored(n, false), touched(n, false);
  for (int v = 0; v < n; ++v) anchored[v] = graph.variables()[v].fixed;
  for (std::size_t f = 0; f < graph.factors().size(); ++f) {
    const auto& vars = graph.factorVariables(f);
    for (int v : vars) touched[v] = true;
    if (vars.size() == 1) anchored[vars[0]] = true;
    for (std::size_t k = 1; k < vars.size(); ++k) parent[findRoot(parent, vars[k])] = findRoot(parent, vars[0]);
  }
  Gauge gauge;
  gauge.held.assign(n, false);
  gauge.component.assign(n, -1);
  std::vector<int> root_component(n, -1), first_of_root(n, -1);
  std::vector<bool> root_anchored(n, false);
  for (int v = 0; v < n; ++v) {
    const int r = findRoot(parent, v);
    if (root_component[r] < 0) {
      root_component[r] = gauge.components++;
      first_of_root[r] = v;
    }
    gauge.component[v] = root_component[r];
    if (anchored[v]) root_anchored[r] = true;
    gauge.held[v] = graph.variables()[v].fixed;
  }
  for (int v = 0; v < n; ++v) {
    const int r = findRoot(parent, v);
    if (first_of_root[r] != v || root_anchored[r]) continue;
    gauge.held[v] = true;
    const std::string id = graph.variables()[v].key.str();
    if (!touched[v])
      gauge.warnings.push_back("variable " + id + " has no factors; it keeps its initial value");
    else if (gauge.components > 1)
      gauge.warnings.push_back("graph is disconnected (" + std::to_string(gauge.components) +
                               " components): variable " + id + " anchors its component");
  }
  return gauge;
}

}  // namespace slamnav::backend
