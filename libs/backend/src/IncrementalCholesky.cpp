// Partial re-elimination of a block Cholesky factor (left-looking per block
// column), CAMD re-ordering of the re-eliminated set, wildfire back-substitution.
#include "slamnav/backend/IncrementalCholesky.h"

#include "CholeskyKernels.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cassert>
#include <numeric>
#include <queue>

#ifdef SLAMNAV_HAVE_CAMD
#include <camd.h>
#else
#include <Eigen/OrderingMethods>
#endif

namespace slamnav::backend {

using namespace cholesky_kernels;

double* ColumnAccumulator::block(int i) { return owner_->accBlock(i); }

void IncrementalCholesky::addVariable(int dim, bool held) {
  dim_.push_back(dim);
  held_.push_back(held);
  pos_.push_back(-1);
  parent_.push_back(-1);
  col_.emplace_back();
  rowlist_.emplace_back();
  adj_.emplace_back();
  y_.push_back(Eigen::VectorXd::Zero(dim));
  is_dirty_.push_back(0);
  acc_off_.push_back(0);
  acc_stamp_.push_back(-1);
  clique_.push_back(-1);
  local_.push_back(-1);
  mark_.push_back(0);
  front_off_.push_back(-1);
}

void IncrementalCholesky::addEdge(int a, int b) {
  if (a == b || held_[a] || held_[b]) return;
  for (auto [x, y] : {std::pair{a, b}, std::pair{b, a}}) {
    auto& n = adj_[x];
    auto it = std::lower_bound(n.begin(), n.end(), y);
    if (it == n.end() || *it != y) n.insert(it, y);
  }
}

double* IncrementalCholesky::accBlock(int i) {
  if (held_[i] || pos_[i] < pos_[cur_]) return nullptr;
  if (acc_stamp_[i] != stamp_) {
    acc_stamp_[i] = stamp_;
    acc_off_[i] = static_cast<int>(acc_.size());
    acc_.resize(acc_.size() + static_cast<std::size_t>(dim_[i]) * dim_[cur_], 0.0);
    acc_rows_.push_back(i);
  }
  return acc_.data() + acc_off_[i];
}

bool IncrementalCholesky::update(const std::vector<int>& changed, const std::vector<int>& last,
                                 const Assemble& assemble) {
  // The re-eliminated set: changed and new columns with all their ancestors.
  std::vector<char> in(dim_.size(), 0);
  std::vector<int> set;
  auto climb = [&](int v) {
    if (mode_ == EliminationMode::Cliques) {
      // Cliques are re-eliminated whole: the touched clique, then the cliques up to the root.
      while (v >= 0 && !held_[v] && !in[v]) {
        if (clique_[v] < 0) {  // never eliminated
          in[v] = 1;
          set.push_back(v);
          break;
        }
        const Clique& c = cliques_[clique_[v]];
        for (int u : c.cols) {
          in[u] = 1;
          set.push_back(u);
        }
        v = parent_[c.cols.back()];
      }
      return;
    }
    for (; v >= 0 && !held_[v] && !in[v]; v = pos_[v] < 0 ? -1 : parent_[v]) {
      in[v] = 1;
      set.push_back(v);
    }
  };
  for (int v : changed) climb(v);
  for (std::size_t v = 0; v < dim_.size(); ++v)
    if (pos_[v] < 0) climb(static_cast<int>(v));
  return eliminate(std::move(set), last, assemble);
}

bool IncrementalCholesky::updateAll(const std::vector<int>& last, const Assemble& assemble) {
  std::vector<int> set;
  for (std::size_t v = 0; v < dim_.size(); ++v)
    if (!held_[v]) set.push_back(static_cast<int>(v));
  return eliminate(std::move(set), last, assemble);
}

/// CAMD on the structure of the Schur complement of the set (H among the set
/// plus, for each column outside whose parent is inside, the clique of its rows),
/// `last` constrained after the others.
std::vector<int> IncrementalCholesky::orderSet(const std::vector<int>& set, const std::vector<int>& last,
                                               const std::vector<SepList>& orphans) const {
  const int n = static_cast<int>(set.size());
  std::vector<int> local(dim_.size(), -1);
  for (int i = 0; i < n; ++i) local[set[i]] = i;
  std::vector<std::vector<int>> nb(n);
  for (int i = 0; i < n; ++i)
    for (int a : adj_[set[i]])
      if (local[a] >= 0) nb[i].push_back(local[a]);
  for (const auto& [rows, first] : orphans)  // an orphaned subtree: its separator forms a clique
    for (std::size_t r = first; r < rows->size(); ++r)
      for (std::size_t s = first; s < rows->size(); ++s)
        if (r != s) nb[local[(*rows)[r]]].push_back(local[(*rows)[s]]);
  std::vector<int> Ap(n + 1, 0), Ai;
  for (int i = 0; i < n; ++i) {
    std::sort(nb[i].begin(), nb[i].end());
    nb[i].erase(std::unique(nb[i].begin(), nb[i].end()), nb[i].end());
    Ai.insert(Ai.end(), nb[i].begin(), nb[i].end());
    Ap[i + 1] = static_cast<int>(Ai.size());
  }
  std::vector<int> group(n, 0);
  for (int v : last)
    if (local[v] >= 0) group[local[v]] = 1;
  std::vector<int> perm(n);
#ifdef SLAMNAV_HAVE_CAMD
  if (n > 1) {
    double control[CAMD_CONTROL], info[CAMD_INFO];
    camd_defaults(control);
    if (Ai.empty()) Ai.push_back(0);
    const int status = camd_order(n, Ap.data(), Ai.data(), perm.data(), control, info, group.data());
    assert(status >= CAMD_OK);
    (void)status;
  } else {
    std::iota(perm.begin(), perm.end(), 0);
  }
#else
  {  // AMD, then the constrained ones moved last (keeping their relative order)
    Eigen::SparseMatrix<double> P(n, n);
    std::vector<Eigen::Triplet<double>> t;
    for (int i = 0; i < n; ++i) {
      t.emplace_back(i, i, 1.0);
      for (int k = Ap[i]; k < Ap[i + 1]; ++k) t.emplace_back(Ai[k], i, 1.0);
    }
    P.setFromTriplets(t.begin(), t.end());
    Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> p;
    Eigen::AMDOrdering<int>()(P, p);
    for (int i = 0; i < n; ++i) perm[p.indices()[i]] = i;
    std::stable_partition(perm.begin(), perm.end(), [&](int i) { return group[i] == 0; });
  }
#endif
  std::vector<int> order(n);
  for (int k = 0; k < n; ++k) order[k] = set[perm[k]];
  return order;
}

bool IncrementalCholesky::eliminate(std::vector<int> set, const std::vector<int>& last, const Assemble& assemble) {
  if (mode_ == EliminationMode::Cliques) return eliminateCliques(std::move(set), last, assemble);
  stats_ = CholeskyStats{};
  stats_.columns = set.size();
  if (set.empty()) return true;
  std::vector<char> in(dim_.size(), 0);
  for (int v : set) in[v] = 1;
  std::vector<SepList> orphans;
  for (int v : set)
    for (const RowEntry& e : rowlist_[v])
      if (!in[e.col] && parent_[e.col] == v) orphans.push_back({&col_[e.col].rows, 1});
  stats_.orphans = orphans.size();
  const std::vector<int> order = orderSet(set, last, orphans);
  // The set's old columns disappear from their rows' row lists (rows of a column are its ancestors, so in the set).
  for (int v : set) {
    auto& rl = rowlist_[v];
    rl.erase(std::remove_if(rl.begin(), rl.end(), [&](const RowEntry& e) { return in[e.col] != 0; }), rl.end());
    col_[v] = Column{};
  }
  // Fresh order keys after every column outside the set: those keep their values,
  // but a column whose parent was re-ordered gets as parent its new first row.
  for (int v : order) pos_[v] = next_pos_++;
  for (int v : set)
    for (const RowEntry& e : rowlist_[v]) {
      if (parent_[e.col] != v) continue;
      const auto& rows = col_[e.col].rows;
      parent_[e.col] = *std::min_element(rows.begin() + 1, rows.end(), [&](int a, int b) { return pos_[a] < pos_[b]; });
    }
  for (int v : order) {
    if (!eliminateColumn(v, assemble)) return false;
    if (!is_dirty_[v]) {
      is_dirty_[v] = 1;
      dirty_.push_back(v);
    }
  }
  return true;
}

bool IncrementalCholesky::eliminateColumn(int j, const Assemble& assemble) {
  const int dj = dim_[j];
  cur_ = j;
  ++stamp_;
  acc_.clear();
  acc_rows_.clear();
  accBlock(j);  // the diagonal block first
  accumulator_.owner_ = this;
  accumulator_.j_ = j;
  accumulator_.rhs_.setZero(dj);
  assemble(j, accumulator_);
  Vec b = accumulator_.rhs_;
  // Left-looking: subtract L(i, k) L(j, k)ᵀ of every earlier column k with L(j, k) ≠ 0.
  for (const RowEntry& e : rowlist_[j]) {
    const Column& c = col_[e.col];
    const int ld = c.off.back(), dk = dim_[e.col];
    const double* Ljk = c.val.data() + c.off[e.index];
    subtractProduct(b, Ljk, ld, dj, dk, y_[e.col], false);
    for (std::size_t r = 1; r < c.rows.size(); ++r) {
      const int i = c.rows[r];
      if (pos_[i] < pos_[j]) continue;
      double* p = accBlock(i);
      subtractOuter(p, c.val.data() + c.off[r], ld, Ljk, ld, dim_[i], dj, dk);
    }
  }
  std::sort(acc_rows_.begin() + 1, acc_rows_.end(), [&](int a, int b2) { return pos_[a] < pos_[b2]; });
  Column& c = col_[j];
  c.rows = acc_rows_;
  c.off.assign(1, 0);
  for (int r : c.rows) c.off.push_back(c.off.back() + dim_[r]);
  const int ld = c.off.back();
  c.val.assign(static_cast<std::size_t>(ld) * dj, 0.0);
  MapM L(c.val.data(), ld, dj, Stride(ld));
  for (std::size_t r = 0; r < c.rows.size(); ++r) {
    const int i = c.rows[r];
    L.block(c.off[r], 0, dim_[i], dj) = MapM(acc_.data() + acc_off_[i], dim_[i], dj, Stride(dim_[i]));
  }
  using Small = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 15, 15>;
  Eigen::LLT<Small> llt(Small(L.topRows(dj)));
  if (llt.info() != Eigen::Success) return false;
  const Small Ljj = llt.matrixL();
  L.topRows(dj) = Ljj;
  if (ld > dj) Ljj.triangularView<Eigen::Lower>().transpose().solveInPlace<Eigen::OnTheRight>(L.bottomRows(ld - dj));
  Ljj.triangularView<Eigen::Lower>().solveInPlace(b);
  y_[j] = b;
  parent_[j] = c.rows.size() > 1 ? c.rows[1] : -1;
  for (std::size_t r = 1; r < c.rows.size(); ++r) rowlist_[c.rows[r]].push_back({j, static_cast<int>(r)});
  return true;
}

bool IncrementalCholesky::solveColumn(int j, std::vector<Eigen::VectorXd>& delta, double wildfire) const {
  const Column& c = col_[j];
  const int dj = dim_[j], ld = c.off.back();
  const CMapM L(c.val.data(), ld, dj, Stride(ld));
  Vec rhs = y_[j];
  for (std::size_t r = 1; r < c.rows.size(); ++r)
    subtractProduct(rhs, c.val.data() + c.off[r], ld, dim_[c.rows[r]], dj, delta[c.rows[r]], true);
  L.topRows(dj).triangularView<Eigen::Lower>().transpose().solveInPlace(rhs);
  const bool changed = delta[j].size() != dj || (rhs - delta[j]).cwiseAbs().maxCoeff() > wildfire;
  delta[j] = rhs;
  return changed;
}

std::vector<int> IncrementalCholesky::backSubstitute(std::vector<Eigen::VectorXd>& delta, double wildfire) {
  if (mode_ == EliminationMode::Cliques) return backSubstituteCliques(delta, wildfire);
  using Item = std::pair<std::int64_t, int>;  // (order key, variable): latest first
  std::priority_queue<Item> queue;
  std::vector<char> queued(dim_.size(), 0);
  for (int v : dirty_) {
    queue.push({pos_[v], v});
    queued[v] = 1;
  }
  std::vector<int> solved;
  while (!queue.empty()) {
    const int j = queue.top().second;
    queue.pop();
    // A descendant's Δ depends on the Δ of its rows, not on their L columns: propagate only a change of Δ_j.
    const bool propagate = solveColumn(j, delta, wildfire);
    solved.push_back(j);
    if (!propagate) continue;
    for (const RowEntry& e : rowlist_[j])
      if (!queued[e.col]) {
        queued[e.col] = 1;
        queue.push({pos_[e.col], e.col});
      }
  }
  for (int v : dirty_) is_dirty_[v] = 0;
  dirty_.clear();
  stats_.solved = solved.size();
  return solved;
}

Eigen::MatrixXd IncrementalCholesky::covariance(const std::vector<int>& vars) const {
  // Σ_SS = Eᵀ H⁻¹ E = ZᵀZ with L Z = E; Z is non-zero only on the ancestors of S.
  std::vector<int> offs;
  int m = 0;
  for (int v : vars) {
    offs.push_back(m);
    m += dim_[v];
  }
  std::vector<int> local(dim_.size(), -1), anc;
  for (int v : vars)
    for (int a = held_[v] ? -1 : v; a >= 0 && local[a] < 0; a = parent_[a]) {
      local[a] = static_cast<int>(anc.size());
      anc.push_back(a);
    }
  std::sort(anc.begin(), anc.end(), [&](int a, int b) { return pos_[a] < pos_[b]; });
  for (std::size_t i = 0; i < anc.size(); ++i) local[anc[i]] = static_cast<int>(i);
  std::vector<Eigen::MatrixXd> Z(anc.size());
  for (std::size_t i = 0; i < anc.size(); ++i) Z[i].setZero(dim_[anc[i]], m);
  for (std::size_t s = 0; s < vars.size(); ++s)
    if (!held_[vars[s]]) Z[local[vars[s]]].middleCols(offs[s], dim_[vars[s]]).setIdentity();
  Eigen::MatrixXd cov = Eigen::MatrixXd::Zero(m, m);
  for (std::size_t i = 0; i < anc.size(); ++i) {
    const int j = anc[i], dj = dim_[j];
    const Column& c = col_[j];
    const int ld = c.off.back();
    const CMapM L(c.val.data(), ld, dj, Stride(ld));
    L.topRows(dj).triangularView<Eigen::Lower>().solveInPlace(Z[i]);
    for (std::size_t r = 1; r < c.rows.size(); ++r)
      Z[local[c.rows[r]]].noalias() -= L.block(c.off[r], 0, dim_[c.rows[r]], dj) * Z[i];
    cov.noalias() += Z[i].transpose() * Z[i];
  }
  return cov;
}

Eigen::MatrixXd IncrementalCholesky::denseFactor(std::vector<int>* order) const {
  std::vector<int> vars;
  for (std::size_t v = 0; v < dim_.size(); ++v)
    if (!held_[v] && pos_[v] >= 0) vars.push_back(static_cast<int>(v));
  std::sort(vars.begin(), vars.end(), [&](int a, int b) { return pos_[a] < pos_[b]; });
  std::vector<int> off(dim_.size(), -1);
  int n = 0;
  for (int v : vars) {
    off[v] = n;
    n += dim_[v];
  }
  Eigen::MatrixXd D = Eigen::MatrixXd::Zero(n, n);
  for (int j : vars) {
    const Column& c = col_[j];
    const int ld = c.off.back();
    const CMapM L(c.val.data(), ld, dim_[j], Stride(ld));
    for (std::size_t r = 0; r < c.rows.size(); ++r)
      D.block(off[c.rows[r]], off[j], dim_[c.rows[r]], dim_[j]) = L.block(c.off[r], 0, dim_[c.rows[r]], dim_[j]);
  }
  if (order) *order = vars;
  return D;
}

}  // namespace slamnav::backend
