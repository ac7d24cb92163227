// g2o text output of poses and relative-pose factors, at full precision.
#include <iomanip>
#include <limits>

#include "slamnav/backend/GraphFile.h"
#include "slamnav/backend/RelativePoseFactor.h"

namespace slamnav::backend {
namespace {

void writeUpper(std::ostream& out, const Information& I) {
  for (int r = 0; r < I.rows(); ++r)
    for (int c = r; c < I.cols(); ++c) out << ' ' << I(r, c);
}

void writeVertex(std::ostream& out, const Variable& v) {
  if (v.kind == VariableKind::Se2) {
    out << "VERTEX_SE2 " << v.key.value << ' ' << v.se2.x() << ' ' << v.se2.y() << ' ' << v.se2.z() << '\n';
  } else if (v.kind == VariableKind::Se3) {
    out << "VERTEX_SE3:QUAT " << v.key.value << ' ' << v.t.x() << ' ' << v.t.y() << ' ' << v.t.z() << ' '
        << v.q.x() << ' ' << v.q.y() << ' ' << v.q.z() << ' ' << v.q.w() << '\n';
  }
}

bool writeEdge(std::ostream& out, const Factor& f) {
  const auto& k = f.keys();
  if (const auto* e2 = dynamic_cast<const RelativePoseFactor2*>(&f)) {
    const auto& m = e2->measurement();
    out << "EDGE_SE2 " << k[0].value << ' ' << k[1].value << ' ' << m.x() << ' ' << m.y() << ' ' << m.z();
  } else if (const auto* e3 = dynamic_cast<const RelativePoseFactor3*>(&f)) {
    const auto& t = e3->translation();
    const auto& q = e3->rotation();
    out << "EDGE_SE3:QUAT " << k[0].value << ' ' << k[1].value << ' ' << t.x() << ' ' << t.y() << ' ' << t.z()
        << ' ' << q.x() << ' ' << q.y() << ' ' << q.z() << ' ' << q.w();
  } else {
    return false;
  }
  writeUpper(out, f.information());
  out << '\n';
  return true;
}

}  // namespace

std::size_t writeG2o(std::ostream& out, const PoseGraph& graph) {
  out << std::setprecision(std::numeric_limits<double>::max_digits10);
  std::size_t skipped = 0;
  for (const auto& v : graph.variables()) {
    writeVertex(out, v);
    skipped += v.kind == VariableKind::Euclidean ? 1 : 0;
  }
  for (const auto& v : graph.variables())
    if (v.fixed && v.kind != VariableKind::Euclidean) out << "FIX " << v.key.value << '\n';
  for (const auto& e : graph.factors()) skipped += writeEdge(out, *e.factor) ? 0 : 1;
  return skipped;
}

}  // namespace slamnav::backend
