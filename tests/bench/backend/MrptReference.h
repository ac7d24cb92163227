// MRPT's mrpt::graphslam::optimize_graph_spa_levmarq on the same 2D graph,
// run in a child process so that a per-file time cap can stop it.
#pragma once

#include "CeresReference.h"

namespace slamnav::bench {

/// `finished` is false when the cap expired (the values are then the input's).
ReferenceResult solveWithMrpt(const backend::PoseGraph& graph, int max_iterations, double cap_s);

}  // namespace slamnav::bench
