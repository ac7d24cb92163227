// Block-level AMD (Eigen's port of Amestoy–Davis–Duff) on the variable graph.
#include "slamnav/backend/BlockOrdering.h"

#include <Eigen/OrderingMethods>
#include <Eigen/SparseCore>
#include <algorithm>
#include <numeric>

namespace slamnav::backend {

std::vector<int> fillReducingOrder(int n, const std::vector<std::pair<int, int>>& edges) {
  std::vector<int> order(n);
  if (n <= 2) {
    std::iota(order.begin(), order.end(), 0);
    return order;
  }
  // Symmetric pattern with the diagonal (values irrelevant), columns sorted and without duplicates
  // (several factors on one pair), built directly in compressed form.
  std::vector<int> start(n + 1, 0);
  for (const auto& [a, b] : edges)
    if (a != b) ++start[a + 1], ++start[b + 1];
  for (int v = 0; v < n; ++v) start[v + 1] += start[v] + 1;
  std::vector<int> idx(start[n]), fill(start.begin(), start.end() - 1);
  for (int v = 0; v < n; ++v) idx[fill[v]++] = v;
  for (const auto& [a, b] : edges)
    if (a != b) idx[fill[a]++] = b, idx[fill[b]++] = a;
  Eigen::SparseMatrix<double> P(n, n);
  P.resizeNonZeros(start[n]);
  int nnz = 0;
  for (int v = 0; v < n; ++v) {
    P.outerIndexPtr()[v] = nnz;
    std::sort(idx.begin() + start[v], idx.begin() + fill[v]);
    const auto last = std::unique(idx.begin() + start[v], idx.begin() + fill[v]);
    for (auto it = idx.begin() + start[v]; it != last; ++it) {
      P.innerIndexPtr()[nnz] = *it;
      P.valuePtr()[nnz++] = 1.0;
    }
  }
  P.outerIndexPtr()[n] = nnz;
  P.data().resize(nnz);
  Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> perm;
  Eigen::AMDOrdering<int> amd;
  amd(P, perm);  // perm.indices()[k] = the node eliminated k-th
  for (int k = 0; k < n; ++k) order[k] = perm.indices()[k];
  return order;
}

std::vector<int> fillReducingOrder(const PoseGraph& graph, const std::vector<bool>& held) {
  const int nv = static_cast<int>(graph.variables().size());
  std::vector<int> local(nv, -1), global;
  for (int v = 0; v < nv; ++v)
    if (held.empty() || !held[v]) {
      local[v] = static_cast<int>(global.size());
      global.push_back(v);
    }
  std::vector<std::pair<int, int>> edges;
  edges.reserve(graph.factors().size());
  for (std::size_t f = 0; f < graph.factors().size(); ++f) {
    const auto& vars = graph.factorVariables(f);
    for (std::size_t i = 0; i < vars.size(); ++i)
      for (std::size_t j = i + 1; j < vars.size(); ++j)
        if (local[vars[i]] >= 0 && local[vars[j]] >= 0) edges.push_back({local[vars[i]], local[vars[j]]});
  }
  std::vector<int> order = fillReducingOrder(static_cast<int>(global.size()), edges);
  for (int& v : order) v = global[v];
  return order;
}

}  // namespace slamnav::backend
