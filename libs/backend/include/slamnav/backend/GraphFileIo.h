// The file edge of the back end: open a pose-graph file (plain or gzipped)
// and parse it, or write one atomically. Cores never see paths.
#pragma once

#include <string>

#include "slamnav/backend/GraphFile.h"

namespace slamnav::backend {

/// common::InputError when the file cannot be opened or parsed (naming file:line).
GraphFile loadGraphFile(const std::string& path, const GraphReadParams& params = {});
/// Writes g2o text to `path` atomically; returns the number of skipped non-g2o factors/variables.
std::size_t saveG2oFile(const std::string& path, const PoseGraph& graph);

}  // namespace slamnav::backend
