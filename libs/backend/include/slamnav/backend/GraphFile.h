// Pose-graph files: g2o (VERTEX_SE2 / EDGE_SE2, VERTEX_SE3:QUAT /
// EDGE_SE3:QUAT, FIX) and TORO (VERTEX2 / EDGE2), parsed from a stream. Edges
// between consecutive ids are odometry, others loop closures. Variables that
// only edges mention get their guess by chaining (spanningTreeInit). Errors
// are common::InputError naming "file:line".
#pragma once

#include <istream>
#include <ostream>
#include <string>
#include <vector>

#include "slamnav/backend/PoseGraph.h"
#include "slamnav/config/Field.h"

namespace slamnav::backend {

struct GraphReadParams {
  /// "error": a NaN / non-symmetric / non-positive-definite information matrix
  /// fails the read; "repair": it is replaced by the nearest positive-definite
  /// matrix (eigenvalues clamped) and a warning names the line.
  std::string bad_information = "error";
  double repair_min_eigenvalue = 1e-6;

  template <class V>
  void visit(V& v) {
    v.field("bad_information", bad_information, "error or repair", config::Choices{{"error", "repair"}});
    v.field("repair_min_eigenvalue", repair_min_eigenvalue, "smallest eigenvalue after repair",
            config::positive());
  }
  void validate() const {}
};

struct GraphFile {
  PoseGraph graph;
  std::vector<std::string> warnings;
  std::size_t chained = 0;  ///< variables whose guess came from chaining
};

GraphFile readGraph(std::istream& in, const std::string& name, const GraphReadParams& params = {});

/// g2o text of the graph's relative-pose factors and poses (other factor
/// types are skipped and counted in the return value).
std::size_t writeG2o(std::ostream& out, const PoseGraph& graph);

}  // namespace slamnav::backend
