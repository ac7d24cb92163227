// Gauge freedom: a pose graph with only relative factors is invariant to a
// global rigid motion. Every connected component needs an anchor — a fixed
// variable or a unary factor (prior, GNSS); otherwise its first variable is
// held in place and, when the graph is disconnected, a warning names it.
#pragma once

#include <string>
#include <vector>

#include "slamnav/backend/PoseGraph.h"

namespace slamnav::backend {

struct Gauge {
  std::vector<bool> held;             ///< per variable: excluded from the system
  std::vector<int> component;         ///< per variable: connected component id
  int components = 0;
  std::vector<std::string> warnings;  ///< disconnected components, isolated variables
};

Gauge chooseGauge(const PoseGraph& graph);

}  // namespace slamnav::backend
