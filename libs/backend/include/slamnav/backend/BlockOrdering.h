// Fill-reducing elimination order of a graph's variables, computed once on the
// variable (block) adjacency: approximate minimum degree on n_vars nodes instead
// of on the n_vars·dim scalar pattern. BlockHessian lays H out in this order, so a
// linear solver can factorise it as given (no per-factorisation permutation), and
// the chordal initialisation's Laplacian systems (same graph) reuse it.
#pragma once

#include <vector>

#include "slamnav/backend/PoseGraph.h"

namespace slamnav::backend {

/// The variables with held[v] == false, in a fill-reducing elimination order (AMD on the
/// graph whose edges are the factors' variable pairs). `held` empty: every variable.
std::vector<int> fillReducingOrder(const PoseGraph& graph, const std::vector<bool>& held);

/// Same, on an explicit undirected adjacency (`edges` as index pairs over n nodes; all nodes ordered).
std::vector<int> fillReducingOrder(int n, const std::vector<std::pair<int, int>>& edges);

}  // namespace slamnav::backend
