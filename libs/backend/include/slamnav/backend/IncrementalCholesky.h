// Block-sparse Cholesky factor H = L Lᵀ (one block column per variable) that is
// updated in place: after some columns of H change, only the changed columns
// and their ancestors in the elimination tree are re-eliminated (iSAM2's
// "top of the Bayes tree", Kaess et al. IJRR 2012 §4–5).
// EliminationMode::Cliques (default): the columns are grouped into cliques
// (fundamental supernodes: a chain of columns with nested structure = one
// Bayes-tree clique, frontal + separator); the affected cliques are
// re-eliminated multifrontally with dense kernels (LLT / TRSM / SYRK on the
// clique's front) and every untouched subtree enters only through its root
// clique's cached update matrix (the Schur complement onto its separator,
// iSAM2's cached marginal factor), so the cost is that of the affected cliques
// and their direct children, not of all their descendants.
// EliminationMode::Columns: left-looking per block column, reading every
// descendant column that has a row in the affected set (session 3). The re-eliminated
// set is re-ordered each time by constrained AMD (CAMD) with the variables of
// the newest factors last, so chains stay short; the untouched columns keep
// their values (they only depend on their own descendants). Back-substitution
// starts from the re-eliminated columns and descends only while the solution
// changes by more than a threshold (iSAM2's wildfire, Alg. 7).
//
//   IncrementalCholesky L;  L.addVariable(3, /*held=*/false); ...
//   L.addEdge(a, b);                                     // H(a, b) may be non-zero
//   L.update(changed, last, assemble);                   // re-eliminate
//   std::vector<int> d = L.backSubstitute(delta, 1e-4);  // Δ of the variables it recomputed
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <vector>

namespace slamnav::backend {

/// Column j of H (rows at or after j in the current order) and its right-hand side b_j.
class ColumnAccumulator {
 public:
  /// Pointer to the dim(i) × dim(j) block H(i, j) (column-major) to add into;
  /// nullptr when i precedes j in the order or is held (nothing to add then).
  double* block(int i);
  double* rhs() { return rhs_.data(); }
  int column() const { return j_; }

 private:
  friend class IncrementalCholesky;
  class IncrementalCholesky* owner_ = nullptr;
  int j_ = -1;
  Eigen::VectorXd rhs_;
};

struct CholeskyStats {
  std::size_t columns = 0;  ///< block columns re-eliminated by the last update()
  std::size_t solved = 0;   ///< block rows recomputed by the last backSubstitute()
  std::size_t cliques = 0;  ///< cliques re-eliminated by the last update() (Cliques mode)
  std::size_t orphans = 0;  ///< untouched subtrees re-attached through their cached update matrix
  std::size_t largest_front = 0;  ///< block rows of the largest front of the last update()
  double order_s = 0, symbolic_s = 0, assemble_s = 0, numeric_s = 0;  ///< last update(): time per phase
};

enum class EliminationMode { Cliques, Columns };

class IncrementalCholesky {
 public:
  using Assemble = std::function<void(int j, ColumnAccumulator& acc)>;

  explicit IncrementalCholesky(EliminationMode mode = EliminationMode::Cliques) : mode_(mode) {}
  EliminationMode mode() const { return mode_; }
  /// Cliques mode: explicit zero block rows accepted per column when chaining a column into its
  /// parent's clique (0: fundamental supernodes only). Takes effect at the next update.
  void setRelaxRows(int rows) { relax_rows_ = rows; }
  /// Cliques mode: number of live cliques and the doubles held in their cached update matrices.
  std::size_t cliqueCount() const { return cliques_.size() - free_cliques_.size(); }
  std::size_t cachedDoubles() const;

  /// Variables are numbered in the order they are added; held ones are not part of the system.
  void addVariable(int dim, bool held);
  /// The structure of H: variables a and b share a factor.
  void addEdge(int a, int b);
  std::size_t size() const { return dim_.size(); }
  bool held(int v) const { return held_[v]; }
  /// Elimination-tree parent of v; -1 at a root or while v was never eliminated.
  int parent(int v) const { return pos_[v] < 0 ? -1 : parent_[v]; }

  /// Re-eliminate the columns `changed` (H column or b changed; new variables
  /// are always included) and their ancestors; `last` are ordered after the
  /// rest of the re-eliminated set. false when H is not positive definite
  /// (the factor must then be rebuilt with updateAll()).
  bool update(const std::vector<int>& changed, const std::vector<int>& last, const Assemble& assemble);
  /// Re-order and re-factorise everything.
  bool updateAll(const std::vector<int>& last, const Assemble& assemble);

  /// Solve Lᵀ Δ = y from the columns re-eliminated since the last call,
  /// descending into a column only when a row it depends on changed by more
  /// than `wildfire` (0: every descendant). Returns the variables whose Δ was recomputed.
  std::vector<int> backSubstitute(std::vector<Eigen::VectorXd>& delta, double wildfire);

  /// Joint covariance (H⁻¹ block) of `vars` in their order; held ones have zero rows.
  Eigen::MatrixXd covariance(const std::vector<int>& vars) const;

  /// Dense L (rows and columns in elimination order, held variables omitted) and
  /// the variables in that order: for tests against a from-scratch factorisation.
  Eigen::MatrixXd denseFactor(std::vector<int>* order) const;
  const CholeskyStats& stats() const { return stats_; }

 private:
  friend class ColumnAccumulator;
  struct Column {
    std::vector<int> rows;  ///< variable of each block row; rows[0] is the column's own variable
    std::vector<int> off;   ///< scalar offset of each block row (size rows + 1)
    std::vector<double> val;  ///< off.back() × dim, column-major
  };
  struct RowEntry {
    int col, index;  ///< column k with L(this, k) ≠ 0 at block row `index` of k
  };

  /// A Bayes-tree clique: frontal columns (elimination order) and the cached
  /// update matrix of its subtree onto its separator.
  struct Clique {
    std::vector<int> cols;  ///< frontal variables, bottom to top
    std::vector<int> sep;   ///< separator variables, in the order of U's block rows
    std::vector<int> sep_off;  ///< scalar offset of each separator block in U (size sep + 1)
    Eigen::MatrixXd U;      ///< Σ of the subtree's contributions to H(sep, sep) (symmetric)
    Eigen::VectorXd u;      ///< and to the forward-solve right-hand side of sep
    int parent = -1;
    std::vector<int> children;
  };
  /// (list, first index used): the separator of an untouched subtree, a clique in the Schur complement.
  using SepList = std::pair<const std::vector<int>*, std::size_t>;

  bool eliminate(std::vector<int> set, const std::vector<int>& last, const Assemble& assemble);
  bool eliminateCliques(std::vector<int> set, const std::vector<int>& last, const Assemble& assemble);
  std::vector<int> backSubstituteCliques(std::vector<Eigen::VectorXd>& delta, double wildfire);
  /// Δ_j = L_jjᵀ⁻¹ (y_j − Σ_r L_rjᵀ Δ_r) into delta[j]; true when it changed by more than `wildfire`
  /// (or had no value yet): the back-substitution step both modes share.
  bool solveColumn(int j, std::vector<Eigen::VectorXd>& delta, double wildfire) const;
  int newClique();
  std::vector<int> orderSet(const std::vector<int>& set, const std::vector<int>& last,
                            const std::vector<SepList>& orphans) const;
  bool eliminateColumn(int j, const Assemble& assemble);
  double* accBlock(int i);

  EliminationMode mode_ = EliminationMode::Cliques;
  std::vector<int> dim_;
  std::vector<bool> held_;
  std::vector<std::int64_t> pos_;  ///< elimination order key, -1: not yet eliminated
  std::vector<int> parent_;        ///< elimination-tree parent, -1: root
  std::vector<Column> col_;
  std::vector<std::vector<RowEntry>> rowlist_;
  std::vector<std::vector<int>> adj_;  ///< H structure (sorted neighbours)
  std::vector<Eigen::VectorXd> y_;     ///< L y = b
  std::vector<int> dirty_;             ///< re-eliminated since the last back-substitution
  std::vector<char> is_dirty_;
  std::int64_t next_pos_ = 0;
  CholeskyStats stats_;
  // Workspace of the column being eliminated.
  int cur_ = -1;
  std::vector<int> acc_off_, acc_stamp_, acc_rows_;
  int stamp_ = 0;
  std::vector<double> acc_;
  ColumnAccumulator accumulator_;
  // Cliques mode.
  std::vector<Clique> cliques_;
  std::vector<int> free_cliques_;
  std::vector<int> clique_;  ///< clique of each variable, -1: none yet
  std::vector<int> local_, mark_, front_off_;  ///< per-variable scratch
  int mark_stamp_ = 0;
  int relax_rows_ = 2;
  std::vector<double> front_;  ///< dense front workspace
};

}  // namespace slamnav::backend
