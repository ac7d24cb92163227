// Spanning-tree chaining and chordal (rotation-first) initialisation.
#include "slamnav/backend/Initialization.h"

#include <Eigen/SVD>
#include <Eigen/SparseCholesky>
#include <complex>
#include <deque>
#include <optional>

#include "slamnav/backend/BlockOrdering.h"
#include "slamnav/backend/Gauge.h"
#include "slamnav/backend/RelativePoseFactor.h"

namespace slamnav::backend {
namespace {

/// A relative-pose factor seen as (rotation R_ab, translation t_ab, weights).
struct Relative {
  int a = -1, b = -1;
  Eigen::MatrixXd R;
  Eigen::VectorXd t;
  double w_rot = 1, w_trans = 1;
};

std::optional<Relative> asRelative(const Factor& fac) {
  Relative r;
  {
    if (const auto* e2 = dynamic_cast<const RelativePoseFactor2*>(&fac)) {
      r.R = rot2(e2->measurement().z());
      r.t = e2->measurement().head<2>();
      r.w_rot = fac.information()(2, 2);
      r.w_trans = fac.information().topLeftCorner(2, 2).trace() / 2;
    } else if (const auto* e3 = dynamic_cast<const RelativePoseFactor3*>(&fac)) {
      r.R = e3->rotation().toRotationMatrix();
      r.t = e3->translation();
      r.w_rot = fac.information().bottomRightCorner(3, 3).trace() / 3;
      r.w_trans = fac.information().topLeftCorner(3, 3).trace() / 3;
    } else {
      return std::nullopt;
    }
  }
  return r;
}

std::vector<Relative> relatives(const PoseGraph& g) {
  std::vector<Relative> out;
  for (std::size_t f = 0; f < g.factors().size(); ++f) {
    std::optional<Relative> r = asRelative(*g.factors()[f].factor);
    if (!r) continue;
    r->a = g.factorVariables(f)[0];
    r->b = g.factorVariables(f)[1];
    out.push_back(std::move(*r));
  }
  return out;
}

/// Roots: `trusted` if given, else the gauge's held variables; plus the first
/// variable of every component that still has none.
std::vector<bool> roots(const PoseGraph& g, const std::vector<bool>& trusted) {
  const Gauge gauge = chooseGauge(g);
  std::vector<bool> r = trusted.empty() ? gauge.held : trusted;
  std::vector<bool> has(gauge.components, false);
  for (std::size_t v = 0; v < r.size(); ++v) has[gauge.component[v]] = has[gauge.component[v]] || r[v];
  for (std::size_t v = 0; v < r.size(); ++v)
    if (!has[gauge.component[v]]) has[gauge.component[v]] = r[v] = true;
  return r;
}

void compose(const Variable& from, const Relative& e, bool forward, Variable& to) {
  if (from.kind == VariableKind::Se2) {
    const double th_ab = std::atan2(e.R(1, 0), e.R(0, 0));
    const double th = forward ? from.se2.z() + th_ab : from.se2.z() - th_ab;
    const Eigen::Vector2d xy = forward ? Eigen::Vector2d(from.se2.head<2>() + rot2(from.se2.z()) * e.t)
                                       : Eigen::Vector2d(from.se2.head<2>() - rot2(th) * e.t);
    to = Variable::makeSe2(to.key, xy.x(), xy.y(), th, to.fixed);
    return;
  }
  const Eigen::Quaterniond q_ab(Eigen::Matrix3d(e.R));
  const Eigen::Quaterniond q = forward ? from.q * q_ab : from.q * q_ab.conjugate();
  const Eigen::Vector3d t = forward ? Eigen::Vector3d(from.t + from.q * Eigen::Vector3d(e.t))
                                    : Eigen::Vector3d(from.t - q * Eigen::Vector3d(e.t));
  to = Variable::makeSe3(to.key, t, q, to.fixed);
}

Eigen::MatrixXd projectToRotation(const Eigen::MatrixXd& M) {
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(M, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::MatrixXd S = Eigen::MatrixXd::Identity(M.rows(), M.cols());
  if ((svd.matrixU() * svd.matrixV().transpose()).determinant() < 0) S(M.rows() - 1, M.cols() - 1) = -1;
  return svd.matrixU() * S * svd.matrixV().transpose();
}

Eigen::MatrixXd solveSpd(std::vector<Eigen::Triplet<double>>& triplets, int n, const Eigen::MatrixXd& B) {
  Eigen::SparseMatrix<double> M(n, n);
  for (int i = 0; i < n; ++i) triplets.emplace_back(i, i, 1e-12);  // keeps isolated rows solvable
  M.setFromTriplets(triplets.begin(), triplets.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(M);
  return ldlt.solve(B);
}

}  // namespace

std::optional<Variable> predictAcross(const Factor& f, const Variable& known, bool known_is_a,
                                      const Variable& unknown) {
  const std::optional<Relative> r = asRelative(f);
  if (!r) return std::nullopt;
  Variable out = unknown;
  compose(known, *r, known_is_a, out);
  return out;
}

std::vector<Variable> spanningTreeInit(const PoseGraph& graph, const std::vector<bool>& trusted) {
  std::vector<Variable> values = graph.variables();
  const std::vector<Relative> rel = relatives(graph);
  std::vector<std::vector<std::pair<int, bool>>> adj(values.size());  // (relative index, forward)
  for (std::size_t i = 0; i < rel.size(); ++i) {
    adj[rel[i].a].push_back({static_cast<int>(i), true});
    adj[rel[i].b].push_back({static_cast<int>(i), false});
  }
  std::vector<bool> done = roots(graph, trusted);
  std::deque<int> queue;
  for (std::size_t v = 0; v < done.size(); ++v)
    if (done[v]) queue.push_back(static_cast<int>(v));
  while (!queue.empty()) {
    const int v = queue.front();
    queue.pop_front();
    for (const auto& [i, forward] : adj[v]) {
      const int next = forward ? rel[i].b : rel[i].a;
      if (done[next]) continue;
      compose(values[v], rel[i], forward, values[next]);
      done[next] = true;
      queue.push_back(next);
    }
  }
  return values;
}

namespace {

/// Unknown numbering shared by both chordal stages: anchors (and variables
/// without relative factors) keep their values.
struct ChordalProblem {
  int D = 2, nf = 0;
  std::vector<int> idx;
  std::vector<bool> in_rel;
};

/// Stage 1: rows of R (columns of Y = Rᵀ) satisfy y_b = R_abᵀ y_a; solve, project onto SO(D).
std::vector<Eigen::MatrixXd> chordalRotations(const std::vector<Variable>& values, const std::vector<Relative>& rel,
                                              const ChordalProblem& P) {
  const int D = P.D;
  auto rotOf = [&](int v) -> Eigen::MatrixXd { return values[v].rotation3().topLeftCorner(D, D); };
  std::vector<Eigen::Triplet<double>> T;
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(P.nf * D, D);
  auto addBlock = [&](int r, int c, const Eigen::MatrixXd& M) {
    for (int i = 0; i < D; ++i)
      for (int j = 0; j < D; ++j) T.emplace_back(r * D + i, c * D + j, M(i, j));
  };
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(D, D);
  for (const auto& e : rel) {
    const int a = P.idx[e.a], b = P.idx[e.b];
    const double w = e.w_rot;
    if (a >= 0) addBlock(a, a, w * I);
    if (b >= 0) addBlock(b, b, w * I);
    if (a >= 0 && b >= 0) {
      addBlock(a, b, -w * e.R);
      addBlock(b, a, -w * e.R.transpose());
    } else if (a >= 0) {
      B.middleRows(a * D, D) += w * e.R * rotOf(e.b).transpose();
    } else if (b >= 0) {
      B.middleRows(b * D, D) += w * e.R.transpose() * rotOf(e.a).transpose();
    }
  }
  const Eigen::MatrixXd Y = solveSpd(T, P.nf * D, B);
  std::vector<Eigen::MatrixXd> R(values.size());
  for (std::size_t v = 0; v < values.size(); ++v)
    if (P.in_rel[v])
      R[v] = P.idx[v] >= 0 ? projectToRotation(Y.middleRows(P.idx[v] * D, D).transpose()) : rotOf(static_cast<int>(v));
  return R;
}

/// Stage 2: translations with rotations fixed, t_b − t_a = R_a t_ab (a weighted Laplacian system).
Eigen::MatrixXd chordalTranslations(const std::vector<Variable>& values, const std::vector<Relative>& rel,
                                    const ChordalProblem& P, const std::vector<Eigen::MatrixXd>& R) {
  std::vector<Eigen::Triplet<double>> T;
  Eigen::MatrixXd Bt = Eigen::MatrixXd::Zero(P.nf, P.D);
  auto pos = [&](int v) -> Eigen::VectorXd {
    return values[v].kind == VariableKind::Se2 ? Eigen::VectorXd(values[v].se2.head<2>()) : Eigen::VectorXd(values[v].t);
  };
  for (const auto& e : rel) {
    const int a = P.idx[e.a], b = P.idx[e.b];
    const double w = e.w_trans;
    const Eigen::VectorXd d = R[e.a] * e.t;
    if (a >= 0) T.emplace_back(a, a, w);
    if (b >= 0) T.emplace_back(b, b, w);
    if (a >= 0 && b >= 0) {
      T.emplace_back(a, b, -w);
      T.emplace_back(b, a, -w);
      Bt.row(b) += w * d.transpose();
      Bt.row(a) -= w * d.transpose();
    } else if (a >= 0) {
      Bt.row(a) += w * (pos(e.b) - d).transpose();
    } else if (b >= 0) {
      Bt.row(b) += w * (pos(e.a) + d).transpose();
    }
  }
  return solveSpd(T, P.nf, Bt);
}

/// SE(2): both stages on one fill-reducing order of the free poses. The rotation
/// stage in complex form (z = e^{iθ}, z_b = e^{iθ_ab} z_a): the real 2×2 system
/// above acts on each column of Rᵀ as this complex multiplication, so its
/// solution (a scaled rotation) projects onto SO(2) by normalising z.
std::vector<Variable> chordal2d(const PoseGraph& graph, const std::vector<bool>& anchor) {
  std::vector<Variable> values = graph.variables();
  struct Rel2 {
    int a, b;
    std::complex<double> w_ab;
    Eigen::Vector2d t;
    double w_rot, w_trans;
  };
  std::vector<Rel2> rel;
  rel.reserve(graph.factors().size());
  for (std::size_t f = 0; f < graph.factors().size(); ++f) {
    const auto* e = dynamic_cast<const RelativePoseFactor2*>(graph.factors()[f].factor.get());
    if (!e) continue;
    const Information& I = e->information();
    rel.push_back({graph.factorVariables(f)[0], graph.factorVariables(f)[1], std::polar(1.0, e->measurement().z()),
                   e->measurement().head<2>(), I(2, 2), 0.5 * (I(0, 0) + I(1, 1))});
  }
  const int nv = static_cast<int>(values.size());
  std::vector<bool> in_rel(nv, false);
  for (const auto& e : rel) in_rel[e.a] = in_rel[e.b] = true;
  std::vector<int> idx(nv, -1);
  int nf = 0;
  for (int v = 0; v < nv; ++v)
    if (in_rel[v] && !anchor[v]) idx[v] = nf++;
  if (nf == 0) return values;
  std::vector<std::pair<int, int>> edges;
  edges.reserve(rel.size());
  for (const auto& e : rel)
    if (idx[e.a] >= 0 && idx[e.b] >= 0) edges.push_back({idx[e.a], idx[e.b]});
  const std::vector<int> order = fillReducingOrder(nf, edges);
  std::vector<int> pos(nf);
  for (int k = 0; k < nf; ++k) pos[order[k]] = k;
  for (int& i : idx)
    if (i >= 0) i = pos[i];
  using C = std::complex<double>;
  std::vector<Eigen::Triplet<C>> TR;
  std::vector<Eigen::Triplet<double>> TT;
  TR.reserve(4 * rel.size() + nf);
  TT.reserve(4 * rel.size() + nf);
  Eigen::VectorXcd bz = Eigen::VectorXcd::Zero(nf);
  for (int i = 0; i < nf; ++i) {
    TR.emplace_back(i, i, 1e-12);  // keeps isolated rows solvable
    TT.emplace_back(i, i, 1e-12);
  }
  auto zOf = [&](int v) { return std::polar(1.0, values[v].se2.z()); };
  for (const auto& e : rel) {
    const int a = idx[e.a], b = idx[e.b];
    const double w = e.w_rot;
    if (a >= 0) TR.emplace_back(a, a, w), TT.emplace_back(a, a, e.w_trans);
    if (b >= 0) TR.emplace_back(b, b, w), TT.emplace_back(b, b, e.w_trans);
    if (a >= 0 && b >= 0) {
      TR.emplace_back(b, a, -w * e.w_ab);
      TR.emplace_back(a, b, -w * std::conj(e.w_ab));
      TT.emplace_back(a, b, -e.w_trans);
      TT.emplace_back(b, a, -e.w_trans);
    } else if (a >= 0) {
      bz[a] += w * std::conj(e.w_ab) * zOf(e.b);
    } else if (b >= 0) {
      bz[b] += w * e.w_ab * zOf(e.a);
    }
  }
  Eigen::SparseMatrix<C> MR(nf, nf);
  MR.setFromTriplets(TR.begin(), TR.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<C>, Eigen::Upper, Eigen::NaturalOrdering<int>> ldlt_r(MR);
  const Eigen::VectorXcd z = ldlt_r.solve(bz);
  std::vector<double> theta(nv);
  for (int v = 0; v < nv; ++v) theta[v] = idx[v] >= 0 ? std::arg(z[idx[v]]) : values[v].se2.z();
  Eigen::MatrixXd bt = Eigen::MatrixXd::Zero(nf, 2);
  for (const auto& e : rel) {
    const int a = idx[e.a], b = idx[e.b];
    const Eigen::Vector2d d = rot2(theta[e.a]) * e.t;
    const double w = e.w_trans;
    if (a >= 0 && b >= 0) {
      bt.row(b) += w * d.transpose();
      bt.row(a) -= w * d.transpose();
    } else if (a >= 0) {
      bt.row(a) += w * (values[e.b].se2.head<2>() - d).transpose();
    } else if (b >= 0) {
      bt.row(b) += w * (values[e.a].se2.head<2>() + d).transpose();
    }
  }
  Eigen::SparseMatrix<double> MT(nf, nf);
  MT.setFromTriplets(TT.begin(), TT.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Upper, Eigen::NaturalOrdering<int>> ldlt_t(MT);
  const Eigen::MatrixXd X = ldlt_t.solve(bt);
  for (int v = 0; v < nv; ++v)
    if (idx[v] >= 0)
      values[v] = Variable::makeSe2(values[v].key, X(idx[v], 0), X(idx[v], 1), theta[v], values[v].fixed);
  return values;
}

}  // namespace

std::vector<Variable> chordalInit(const PoseGraph& graph) {
  std::vector<Variable> values = graph.variables();
  const std::vector<bool> anchor = roots(graph, {});
  bool planar = true;
  for (std::size_t f = 0; f < graph.factors().size() && planar; ++f)
    planar = dynamic_cast<const RelativePoseFactor3*>(graph.factors()[f].factor.get()) == nullptr;
  if (planar) return chordal2d(graph, anchor);
  const std::vector<Relative> rel = relatives(graph);
  if (rel.empty()) return values;
  ChordalProblem P;
  P.D = values[rel[0].a].kind == VariableKind::Se2 ? 2 : 3;
  P.in_rel.assign(values.size(), false);
  for (const auto& e : rel) P.in_rel[e.a] = P.in_rel[e.b] = true;
  P.idx.assign(values.size(), -1);
  for (std::size_t v = 0; v < values.size(); ++v)
    if (P.in_rel[v] && !anchor[v]) P.idx[v] = P.nf++;
  const std::vector<Eigen::MatrixXd> R = chordalRotations(values, rel, P);
  const Eigen::MatrixXd X = chordalTranslations(values, rel, P, R);
  for (std::size_t v = 0; v < values.size(); ++v) {
    if (P.idx[v] < 0) continue;
    Variable& var = values[v];
    const Eigen::VectorXd t = X.row(P.idx[v]).transpose();
    if (P.D == 2) var = Variable::makeSe2(var.key, t.x(), t.y(), std::atan2(R[v](1, 0), R[v](0, 0)), var.fixed);
    else var = Variable::makeSe3(var.key, t, Eigen::Quaterniond(Eigen::Matrix3d(R[v])), var.fixed);
  }
  return values;
}

}  // namespace slamnav::backend
