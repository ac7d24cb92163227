// g2o / TORO text parsing: records first (vertices may follow the edges that
// use them), then the graph, then chaining for variables without a vertex line.
#include <map>
#include <sstream>

#include "slamnav/backend/GraphFile.h"
#include "slamnav/backend/Initialization.h"
#include "slamnav/backend/RelativePoseFactor.h"

namespace slamnav::backend {
namespace {

struct VertexRecord {
  int line;
  std::uint64_t id;
  bool se3;
  std::vector<double> v;  // x y th | x y z qx qy qz qw
};

struct EdgeRecord {
  int line;
  std::uint64_t a, b;
  bool se3;
  std::vector<double> m;  // measurement then information
};

struct Records {
  std::vector<VertexRecord> vertices;
  std::vector<EdgeRecord> edges;
  std::vector<std::pair<int, std::uint64_t>> fixes;
  std::map<std::string, std::pair<int, int>> skipped;  // tag -> (count, first line)
};

class LineParser {
 public:
  LineParser(const std::string& name, int line, std::istringstream& in) : name_(name), line_(line), in_(in) {}
  [[noreturn]] void fail(const std::string& problem) const {
    throw common::InputError(name_ + ":" + std::to_string(line_), common::InputError::kNoRecord, problem);
  }
  std::uint64_t id(const char* tag) {
    long long v;
    if (!(in_ >> v)) fail(std::string("malformed id in ") + tag);
    if (v < 0) fail(std::string("negative id in ") + tag);
    return static_cast<std::uint64_t>(v);
  }
  std::vector<double> numbers(const char* tag, int n) {
    std::vector<double> out(n);
    for (int i = 0; i < n; ++i)
      if (!(in_ >> out[i])) fail(std::string(tag) + ": expected " + std::to_string(n) + " numbers, got " +
                                 std::to_string(i));
    return out;
  }

 private:
  const std::string& name_;
  int line_;
  std::istringstream& in_;
};

void parseLine(const std::string& text, int line, const std::string& name, Records& rec) {
  std::istringstream in(text);
  std::string tag;
  if (!(in >> tag) || tag[0] == '#') return;
  LineParser p(name, line, in);
  if (tag == "VERTEX_SE2" || tag == "VERTEX2") {
    const auto id = p.id(tag.c_str());
    rec.vertices.push_back({line, id, false, p.numbers(tag.c_str(), 3)});
  } else if (tag == "VERTEX_SE3:QUAT") {
    const auto id = p.id(tag.c_str());
    rec.vertices.push_back({line, id, true, p.numbers(tag.c_str(), 7)});
  } else if (tag == "EDGE_SE2" || tag == "EDGE2" || tag == "EDGE_SE3:QUAT") {
    const bool se3 = tag == "EDGE_SE3:QUAT";
    const auto a = p.id(tag.c_str());
    const auto b = p.id(tag.c_str());
    auto m = p.numbers(tag.c_str(), se3 ? 7 + 21 : 3 + 6);
    if (tag == "EDGE2") {  // TORO: xx xy yy tt xt yt -> g2o order xx xy xt yy yt tt
      const std::vector<double> t(m.begin() + 3, m.end());
      m = {m[0], m[1], m[2], t[0], t[1], t[4], t[2], t[5], t[3]};
    }
    rec.edges.push_back({line, a, b, se3, std::move(m)});
  } else if (tag == "FIX") {
    rec.fixes.push_back({line, p.id("FIX")});
  } else {
    auto& s = rec.skipped[tag];
    if (s.first++ == 0) s.second = line;
  }
}

Information upperToInformation(const std::vector<double>& m, int offset, int n) {
  Information I(n, n);
  int k = offset;
  for (int r = 0; r < n; ++r)
    for (int c = r; c < n; ++c) I(r, c) = I(c, r) = m[k++];
  return I;
}

Variable makeVertex(const VertexRecord& r) {
  const Key k(r.id);
  if (!r.se3) return Variable::makeSe2(k, r.v[0], r.v[1], r.v[2]);
  return Variable::makeSe3(k, {r.v[0], r.v[1], r.v[2]}, Eigen::Quaterniond(r.v[6], r.v[3], r.v[4], r.v[5]));
}

std::shared_ptr<const Factor> makeEdge(const EdgeRecord& e, const Information& info) {
  const FactorRole role = (e.a + 1 == e.b || e.b + 1 == e.a) ? FactorRole::Odometry : FactorRole::LoopClosure;
  const auto& m = e.m;
  if (!e.se3) return std::make_shared<RelativePoseFactor2>(Key(e.a), Key(e.b), Eigen::Vector3d(m[0], m[1], m[2]),
                                                          Eigen::Matrix3d(info), role);
  const Eigen::Quaterniond q(m[6], m[3], m[4], m[5]);
  if (!(std::abs(q.norm() - 1.0) < 1e-3)) throw GraphError("measurement quaternion is not unit length");
  return std::make_shared<RelativePoseFactor3>(Key(e.a), Key(e.b), Eigen::Vector3d(m[0], m[1], m[2]), q,
                                               Eigen::Matrix<double, 6, 6>(info), role);
}

/// Adds every edge record (creating variables that only edges mention), with
/// the information policy applied; InputError naming file:line otherwise.
void addEdges(const Records& rec, const std::string& name, const GraphReadParams& params, GraphFile& out) {
  auto fail = [&](int line, const std::string& problem) {
    throw common::InputError(name + ":" + std::to_string(line), common::InputError::kNoRecord, problem);
  };
  for (const auto& e : rec.edges) {
    for (auto id : {e.a, e.b})
      if (!out.graph.has(Key(id)))
        out.graph.addVariable(e.se3 ? Variable::makeSe3(Key(id), Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity())
                                    : Variable::makeSe2(Key(id), 0, 0, 0));
    Information info = upperToInformation(e.m, e.se3 ? 7 : 3, e.se3 ? 6 : 3);
    const InformationProblem problem = checkInformation(info);
    if (problem != InformationProblem::None) {
      if (params.bad_information == "error" || problem == InformationProblem::NotFinite)
        fail(e.line, std::string("edge ") + std::to_string(e.a) + "-" + std::to_string(e.b) + ": " + describe(problem));
      info = nearestPositiveDefinite(info, params.repair_min_eigenvalue);
      out.warnings.push_back(name + ":" + std::to_string(e.line) + ": " + describe(problem) + ", repaired");
    }
    try {
      out.graph.addFactor(makeEdge(e, info), nullptr, "line " + std::to_string(e.line));
    } catch (const GraphError& err) {
      fail(e.line, err.what());
    }
  }
}

}  // namespace

GraphFile readGraph(std::istream& in, const std::string& name, const GraphReadParams& params) {
  Records rec;
  std::string text;
  for (int line = 1; std::getline(in, text); ++line) parseLine(text, line, name, rec);
  auto fail = [&](int line, const std::string& problem) -> void {
    throw common::InputError(name + ":" + std::to_string(line), common::InputError::kNoRecord, problem);
  };
  GraphFile out;
  std::map<std::uint64_t, int> vertex_line;
  for (const auto& v : rec.vertices) {
    const auto [it, fresh] = vertex_line.emplace(v.id, v.line);
    if (!fresh) fail(v.line, "duplicate vertex id " + std::to_string(v.id) + " (first at line " + std::to_string(it->second) + ")");
    if (v.se3 && !(std::abs(Eigen::Vector4d(v.v[3], v.v[4], v.v[5], v.v[6]).norm() - 1.0) < 1e-3))
      fail(v.line, "vertex quaternion is not unit length");
    out.graph.addVariable(makeVertex(v));
  }
  for (const auto& [line, id] : rec.fixes) {
    if (!out.graph.has(Key(id))) fail(line, "FIX of unknown vertex " + std::to_string(id));
    out.graph.setFixed(Key(id), true);
  }
  addEdges(rec, name, params, out);
  for (const auto& [tag, s] : rec.skipped)
    out.warnings.push_back(name + ": ignored " + std::to_string(s.first) + " line(s) with unsupported tag " + tag +
                           " (first at line " + std::to_string(s.second) + ")");
  std::vector<bool> trusted(out.graph.variables().size(), false);
  for (std::size_t v = 0; v < trusted.size(); ++v) {
    trusted[v] = vertex_line.count(out.graph.variables()[v].key.index()) > 0;
    out.chained += trusted[v] ? 0 : 1;
  }
  if (out.chained > 0) {
    const bool any_trusted = out.chained < trusted.size();
    out.graph.setValues(spanningTreeInit(out.graph, any_trusted ? trusted : std::vector<bool>{}));
  }
  return out;
}

}  // namespace slamnav::backend
