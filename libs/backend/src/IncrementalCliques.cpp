// EliminationMode::Cliques of IncrementalCholesky: the affected part of the
// factor is re-eliminated multifrontally, one Bayes-tree clique at a time.
//  1. the affected set is closed over whole cliques and their ancestors; the
//     cliques hanging off it untouched ("orphans") keep their L columns and
//     their cached update matrix U (the Schur complement of their subtree onto
//     their separator) and right-hand side u;
//  2. the set is re-ordered by CAMD (its H structure plus each orphan's
//     separator as a clique, the newest variables last), the symbolic
//     structure of every new column follows from H, the orphans and the new
//     children, and chains of columns with nested structure become cliques
//     (fundamental supernodes);
//  3. each new clique, children first: its dense front = the H columns of its
//     frontal variables + the extend-add of its children's U (new and
//     orphaned); L_A = chol(A), L_B = B L_A⁻ᵀ, U = C − L_B L_Bᵀ (Eigen LLT /
//     TRSM / SYRK), y = L_A⁻¹ r_A, u = r_B − L_B y; L goes to the per-column
//     storage the back-substitution and the covariances read;
//  4. back-substitution walks the clique tree from the re-eliminated cliques
//     down, entering a child only when a variable of its separator changed
//     by more than the wildfire threshold (iSAM2, Kaess et al. IJRR 2012 Alg. 7).
#include <Eigen/Cholesky>
#include <algorithm>
#include <chrono>
#include <queue>

#include "CholeskyKernels.h"
#include "slamnav/backend/IncrementalCholesky.h"

namespace slamnav::backend {

using namespace cholesky_kernels;

namespace {
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }
}  // namespace

int IncrementalCholesky::newClique() {
  if (!free_cliques_.empty()) {
    const int c = free_cliques_.back();
    free_cliques_.pop_back();
    return c;
  }
  cliques_.emplace_back();
  return static_cast<int>(cliques_.size()) - 1;
}

std::size_t IncrementalCholesky::cachedDoubles() const {
  std::size_t n = 0;
  for (const Clique& c : cliques_) n += static_cast<std::size_t>(c.U.size() + c.u.size());
  return n;
}

bool IncrementalCholesky::eliminateCliques(std::vector<int> set, const std::vector<int>& last,
                                           const Assemble& assemble) {
  stats_ = CholeskyStats{};
  stats_.columns = set.size();
  if (set.empty()) return true;
  auto t0 = Clock::now();
  const int m = static_cast<int>(set.size());
  std::vector<char> in(dim_.size(), 0);
  for (int v : set) in[v] = 1;
  // The old cliques of the set go; their children outside the set are the orphans.
  std::vector<int> orphans, old;
  for (int v : set) {
    const int c = clique_[v];
    if (c < 0 || cliques_[c].cols.front() != v) continue;
    old.push_back(c);
    for (int d : cliques_[c].children)
      if (!in[cliques_[d].cols.front()]) orphans.push_back(d);
  }
  for (int c : old) {
    cliques_[c] = Clique{};
    free_cliques_.push_back(c);
  }
  for (int v : set) clique_[v] = -1;
  std::vector<SepList> seps;
  for (int d : orphans) seps.push_back({&cliques_[d].sep, 0});
  stats_.orphans = orphans.size();
  const std::vector<int> order = orderSet(set, last, seps);
  for (int t = 0; t < m; ++t) {
    pos_[order[t]] = next_pos_++;
    local_[order[t]] = t;
  }
  stats_.order_s = since(t0);
  t0 = Clock::now();

  // Symbolic: the rows of every new column (its H neighbours later in the order,
  // the separators of the orphans and the new children it is the first row of).
  std::vector<std::vector<int>> attach(m), kids(m), rows(m);
  for (int d : orphans) {
    const auto& sep = cliques_[d].sep;
    const int s = *std::min_element(sep.begin(), sep.end(), [&](int a, int b) { return pos_[a] < pos_[b]; });
    attach[local_[s]].push_back(d);
    parent_[cliques_[d].cols.back()] = s;
  }
  const auto byPos = [&](int a, int b) { return pos_[a] < pos_[b]; };
  for (int t = 0; t < m; ++t) {
    const int v = order[t];
    ++mark_stamp_;
    mark_[v] = mark_stamp_;
    std::vector<int>& r = rows[t];
    r.push_back(v);
    const auto add = [&](int a) {
      if (mark_[a] != mark_stamp_) {
        mark_[a] = mark_stamp_;
        r.push_back(a);
      }
    };
    for (int a : adj_[v])
      if (in[a] && pos_[a] > pos_[v]) add(a);
    for (int d : attach[t])
      for (int s : cliques_[d].sep) add(s);
    for (int k : kids[t])
      for (std::size_t i = 1; i < rows[k].size(); ++i) add(rows[k][i]);
    std::sort(r.begin() + 1, r.end(), byPos);
    parent_[v] = r.size() > 1 ? r[1] : -1;
    if (parent_[v] >= 0) kids[local_[parent_[v]]].push_back(t);
  }
  // Cliques: chains of columns into their parent whose structure is the child's minus the child
  // (fundamental supernodes), relaxed: a few explicit zero block rows per column are accepted
  // (kRelaxRows, or an eighth of the front) for fewer, larger dense fronts.
  std::vector<int> cl(m, -1), zeros(m, 0);
  for (int t = 0; t < m; ++t) {
    if (cl[t] < 0) {
      cl[t] = newClique();
      cliques_[cl[t]].cols.push_back(order[t]);
    }
    clique_[order[t]] = cl[t];
    const int p = parent_[order[t]];
    if (p < 0) continue;
    const int tp = local_[p];
    // Merging t's clique into p pads every column of it with the rows p has beyond t's structure.
    const int extra = static_cast<int>(rows[tp].size() + 1) - static_cast<int>(rows[t].size());
    const int ncols = static_cast<int>(cliques_[cl[t]].cols.size());
    if (cl[tp] < 0 && zeros[t] + extra * ncols <= std::max(relax_rows_ * ncols, static_cast<int>(rows[t].size()) * ncols / 8)) {
      cl[tp] = cl[t];
      zeros[tp] = zeros[t] + extra * ncols;
      cliques_[cl[t]].cols.push_back(p);
    }
  }
  for (int t = 0; t < m; ++t) {
    Clique& c = cliques_[cl[t]];
    if (c.cols.back() != order[t]) continue;  // once per clique, at its top
    const std::vector<int>& top = rows[t];
    c.sep.assign(top.begin() + 1, top.end());
    c.sep_off.assign(1, 0);
    for (int s : c.sep) c.sep_off.push_back(c.sep_off.back() + dim_[s]);
    c.parent = parent_[order[t]] >= 0 ? cl[local_[parent_[order[t]]]] : -1;
    if (c.parent >= 0) cliques_[c.parent].children.push_back(cl[t]);
  }
  for (int d : orphans) {
    const int p = cl[local_[parent_[cliques_[d].cols.back()]]];
    cliques_[d].parent = p;
    cliques_[p].children.push_back(d);
  }
  stats_.symbolic_s = since(t0);
  t0 = Clock::now();

  // Numeric, each clique once all its children are done (at its top column).
  bool ok = true;
  for (int t = 0; t < m && ok; ++t) {
    const int ci = cl[t];
    if (cliques_[ci].cols.back() != order[t]) continue;
    ++stats_.cliques;
    Clique& c = cliques_[ci];
    std::vector<int> front = c.cols;  // frontal variables, then the separator
    front.insert(front.end(), c.sep.begin(), c.sep.end());
    stats_.largest_front = std::max(stats_.largest_front, front.size());
    int F = 0;
    for (int v : front) {
      front_off_[v] = F;
      F += dim_[v];
    }
    int p = 0;
    for (int v : c.cols) p += dim_[v];
    const int q = F - p;
    front_.assign(static_cast<std::size_t>(F) * (F + 1), 0.0);  // F × F front, then the right-hand side
    MapM W(front_.data(), F, F, Stride(F));
    Eigen::Map<Eigen::VectorXd> r(front_.data() + static_cast<std::size_t>(F) * F, F);
    // H columns of the frontal variables.
    const auto ta = Clock::now();
    for (int j : c.cols) {
      const int dj = dim_[j], oj = front_off_[j];
      cur_ = j;
      ++stamp_;
      acc_.clear();
      acc_rows_.clear();
      accBlock(j);
      accumulator_.owner_ = this;
      accumulator_.j_ = j;
      accumulator_.rhs_.setZero(dj);
      assemble(j, accumulator_);
      r.segment(oj, dj) += accumulator_.rhs_;
      for (int i : acc_rows_)
        W.block(front_off_[i], oj, dim_[i], dj) += MapM(acc_.data() + acc_off_[i], dim_[i], dj, Stride(dim_[i]));
    }
    stats_.assemble_s += since(ta);
    // Extend-add of the children's update matrices (lower triangle of the front).
    for (int d : c.children) {
      const Clique& k = cliques_[d];
      for (std::size_t a = 0; a < k.sep.size(); ++a) {
        const int va = k.sep[a], oa = front_off_[va], da = dim_[va], ka = k.sep_off[a];
        r.segment(oa, da) += k.u.segment(ka, da);
        for (std::size_t b = 0; b <= a; ++b) {
          const int vb = k.sep[b], ob = front_off_[vb], db = dim_[vb], kb = k.sep_off[b];
          if (oa >= ob) W.block(oa, ob, da, db) += k.U.block(ka, kb, da, db);
          else W.block(ob, oa, db, da) += k.U.block(ka, kb, da, db).transpose();
        }
      }
    }
    // Dense partial factorisation of the front.
    auto A = W.topLeftCorner(p, p);
    Eigen::LLT<Eigen::Ref<Eigen::MatrixXd, 0, Stride>> llt(A);
    if (llt.info() != Eigen::Success) {
      ok = false;
      break;
    }
    auto rA = r.head(p);
    A.triangularView<Eigen::Lower>().solveInPlace(rA);
    if (q > 0) {
      auto B = W.bottomLeftCorner(q, p);
      A.triangularView<Eigen::Lower>().transpose().solveInPlace<Eigen::OnTheRight>(B);
      auto C = W.bottomRightCorner(q, q);
      C.selfadjointView<Eigen::Lower>().rankUpdate(B, -1.0);
      r.tail(q).noalias() -= B * rA;
      c.U = C;
      c.U.triangularView<Eigen::StrictlyUpper>() = C.transpose();
      c.u = r.tail(q);
    }
    // L columns and y of the frontal variables.
    std::size_t first = 0;
    for (int j : c.cols) {
      const int dj = dim_[j], oj = front_off_[j], ld = F - oj;
      Column& col = col_[j];
      col.rows.assign(front.begin() + static_cast<long>(first), front.end());
      col.off.assign(1, 0);
      for (int v : col.rows) col.off.push_back(col.off.back() + dim_[v]);
      col.val.resize(static_cast<std::size_t>(ld) * dj);
      MapM L(col.val.data(), ld, dj, Stride(ld));
      L = W.block(oj, oj, ld, dj);
      L.topRows(dj).triangularView<Eigen::StrictlyUpper>().setZero();
      y_[j] = r.segment(oj, dj);
      if (!is_dirty_[j]) {
        is_dirty_[j] = 1;
        dirty_.push_back(j);
      }
      ++first;
    }
  }
  for (int v : set) local_[v] = -1;
  stats_.numeric_s = since(t0) - stats_.assemble_s;
  return ok;
}

std::vector<int> IncrementalCholesky::backSubstituteCliques(std::vector<Eigen::VectorXd>& delta, double wildfire) {
  using Item = std::pair<std::int64_t, int>;  // (order key of the clique's top, clique): latest first
  std::priority_queue<Item> queue;
  std::vector<char> queued(cliques_.size(), 0);
  const auto push = [&](int c) {
    if (queued[c]) return;
    queued[c] = 1;
    queue.push({pos_[cliques_[c].cols.back()], c});
  };
  for (int v : dirty_)
    if (clique_[v] >= 0) push(clique_[v]);
  ++mark_stamp_;  // mark_[v] == stamp: Δ_v changed by more than `wildfire`
  std::vector<int> solved;
  while (!queue.empty()) {
    const Clique& c = cliques_[queue.top().second];
    queue.pop();
    for (auto it = c.cols.rbegin(); it != c.cols.rend(); ++it) {
      const int j = *it;
      if (solveColumn(j, delta, wildfire)) mark_[j] = mark_stamp_;
      solved.push_back(j);
    }
    for (int d : c.children) {
      if (queued[d]) continue;
      for (int s : cliques_[d].sep)
        if (mark_[s] == mark_stamp_) {
          push(d);
          break;
        }
    }
  }
  for (int v : dirty_) is_dirty_[v] = 0;
  dirty_.clear();
  stats_.solved = solved.size();
  return solved;
}

}  // namespace slamnav::backend
