// Block-level AMD (Eigen's port of Amestoy–Davis–Duff) on the variable graph.
#include "slamnav/backend/BlockOrdering.h"

#include <Eigen/OrderingMethods>
#include <Eigen/SparseCore>
#include <numeric>

namespace slamnav::backend {

std::vector<int> fillReducingOrder(int n, const std::vector<std::pair<int, int>>& edges) {
  std::vector<int> order(n);
  if (n <= 2) {
    std::iota(order.begin(), order.end(), 0);
    return order;
  }
  // Pattern (values irrelevant) with both triangles and the diagonal, built column by column.
  std::vector<int> count(n + 1, 1);
  for (const auto& [a, b] : edges)
    if (a != b) ++count[a], ++count[b];
  Eigen::SparseMatrix<double> P(n, n);
  P.reserve(Eigen::Map<Eigen::VectorXi>(count.data(), n));
  for (int v = 0; v < n; ++v) P.insert(v, v) = 1.0;
  for (const auto& [a, b] : edges)
    if (a != b) {
      P.coeffRef(a, b) = 1.0;  // duplicates (several factors on one pair) collapse here
      P.coeffRef(b, a) = 1.0;
    }
  P.makeCompressed();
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
