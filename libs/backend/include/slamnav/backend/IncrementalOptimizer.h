// Online pose-graph optimisation for SLAM front ends, after iSAM2
// (Kaess et al., IJRR 2012; seed 000 §2.4):
//  - each factor keeps its linearisation at its variables' linearisation
//    points; an update re-linearises only factors of variables whose delta
//    exceeds relinearize_threshold (plus new factors), and all of them every
//    full_relinearize_every solving updates;
//  - a new pose hanging off the graph by a single relative factor (plain
//    odometry) is placed exactly by composition, without a solve (O(1));
//  - otherwise one Gauss–Newton step of the linearised system (H Δ = −g) per
//    iteration, at most max_iterations_per_update. With factorization=partial
//    the Cholesky factor is kept between updates and only the columns of the
//    changed variables and their elimination-tree ancestors are re-eliminated
//    (IncrementalCholesky); back-substitution stops where Δ changes by less
//    than wildfire_threshold. factorization=full re-factorises the whole
//    system each solving update (the previous behaviour, kept for comparison);
//  - the result says which poses moved more than move_threshold.
//
//   IncrementalOptimizer opt;
//   opt.addVariable(Variable::makeSe2(Key(0), 0, 0, 0, /*fixed=*/true));
//   opt.addVariable(guess); opt.addFactor(std::make_shared<RelativePoseFactor2>(...));
//   UpdateResult r = opt.update();   // r.moved, r.chi2
//   opt.variable(Key(1)); opt.marginalCovariance({Key(1)});
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "slamnav/backend/IncrementalCholesky.h"
#include "slamnav/backend/Marginals.h"
#include "slamnav/backend/Optimizer.h"
#include "slamnav/backend/PoseGraph.h"
#include "slamnav/config/Field.h"

namespace slamnav::backend {

struct IncrementalParams {
  double relinearize_threshold = 0.1;    ///< max |Δ| component (m or rad) before re-linearising a variable (GTSAM's default)
  int full_relinearize_every = 50;       ///< a full re-linearisation spread over this many solving updates (0: never); it
                                         ///< takes the variables whose |Δ| exceeds relinearize_threshold / 10
  int max_iterations_per_update = 1;     ///< Gauss–Newton steps per update (iSAM2 takes one)
  double move_threshold = 1e-4;          ///< a pose "moved" when it changed by more (m or rad)
  std::string linear_solver = "auto";   ///< factorization=full only
  std::string factorization = "partial"; ///< partial: re-eliminate only the affected cliques; column: per column (session 3); full: everything each solve
  double wildfire_threshold = 1e-4;      ///< back-substitution stops below this change of Δ (m or rad); 0: exact
  int max_update_columns = 0;            ///< partial: re-linearisation beyond this many re-eliminated columns waits (0: no limit)

  template <class V>
  void visit(V& v) {
    v.field("relinearize_threshold", relinearize_threshold, "re-linearise a variable when |delta| exceeds (m/rad)",
            config::positive());
    v.field("full_relinearize_every", full_relinearize_every,
            "a full re-linearisation spread over this many solving updates (a slice each: the variables whose "
            "|delta| exceeds a tenth of relinearize_threshold), 0 = never",
            config::nonNegative());
    v.field("max_iterations_per_update", max_iterations_per_update, "Gauss-Newton steps per update",
            config::atLeast(1));
    v.field("move_threshold", move_threshold, "report a pose as moved above this change (m/rad)",
            config::positive());
    v.field("linear_solver", linear_solver, "auto, eigen_ldlt or cholmod (factorization = full)",
            config::Choices{linearSolverNames()});
    v.field("factorization", factorization,
            "partial: keep the Cholesky factor and re-eliminate only the affected cliques (multifrontal, cached "
            "subtree updates); column: session 3's update (per block column, left-looking, periodic slice gated at "
            "wildfire_threshold); full: refactorise everything",
            config::Choices{{"partial", "column", "full"}});
    v.field("wildfire_threshold", wildfire_threshold,
            "back-substitution skips subtrees whose solution changes less than this (m/rad), 0 = exact",
            config::nonNegative());
    v.field("max_update_columns", max_update_columns,
            "partial: re-linearisations that would re-eliminate more columns wait for later updates, 0 = no limit",
            config::nonNegative());
  }
  void validate() const {}
};

/// Where an update's time went (factorization = partial / column), seconds.
struct UpdateTiming {
  double relinearize = 0;      ///< choosing and re-linearising factors
  double order = 0;            ///< CAMD of the re-eliminated set
  double symbolic = 0;         ///< structure of the new columns, cliques (partial)
  double assemble = 0;         ///< H columns from the cached linearisations
  double numeric = 0;          ///< re-elimination without assembly
  double back_substitute = 0;  ///< Lᵀ Δ = y and the new estimates
  double chi2 = 0;             ///< χ² of the factors of the changed variables
};

struct UpdateResult {
  std::vector<Key> moved;       ///< variables whose estimate changed by more than move_threshold
  bool solved = false;          ///< false: only odometry leaves were placed, no linear solve
  int iterations = 0;
  std::size_t relinearized = 0; ///< factors re-linearised in this update
  double chi2 = 0;              ///< Σ rᵀΩr at the new estimate (only computed when solved)
  double seconds = 0;
  std::size_t eliminated = 0;   ///< block columns re-eliminated (factorization = partial)
  std::size_t back_substituted = 0;  ///< variables whose Δ was recomputed (factorization = partial)
  bool failed = false;          ///< the linear system was singular; estimates unchanged
  std::vector<Key> relinearized_variables;  ///< variables whose linearisation point was reset (threshold or slice)
  /// Variables whose Δ exceeds relinearize_threshold and that wait for re-linearisation (moved by this
  /// update, or deferred by max_update_columns; factorization = partial). The next solving update()
  /// takes them first; an update() with nothing added solves while any are pending.
  std::vector<Key> pending;
  UpdateTiming timing;          ///< per phase (factorization = partial / column)
  std::size_t cliques = 0;      ///< cliques re-eliminated (factorization = partial)
};

class IncrementalOptimizer {
 public:
  explicit IncrementalOptimizer(IncrementalParams params = {});
  ~IncrementalOptimizer();

  /// GraphError on a duplicate key.
  void addVariable(const Variable& v);
  /// GraphError on an unknown key, wrong kind or bad information; nothing is added then.
  void addFactor(std::shared_ptr<const Factor> f, std::shared_ptr<const RobustKernel> kernel = nullptr);
  UpdateResult update();

  const Variable& variable(Key k) const { return graph_.variable(k); }
  const PoseGraph& graph() const { return graph_; }  ///< values = current estimates
  double chi2() const { return graph_.chi2(); }
  /// Joint covariance of `keys` at the current linearisation; nullopt if singular.
  std::optional<MarginalCovariance> marginalCovariance(const std::vector<Key>& keys);

 private:
  struct System;
  struct Components {  ///< union–find over variables: which component is anchored, which variable holds its gauge
    std::vector<int> parent, gauge;
    std::vector<char> anchored;
    int find(int v);
  };
  struct Before {  ///< values before this update of the variables it changed
    std::vector<int> vars;
    std::vector<Variable> values;
    std::vector<char> seen;
  };
  bool placeLeaves(Before& before);
  void setEstimate(int v, const Variable& x, Before& before);
  void updateChi2(const std::vector<int>& vars);
  std::vector<int> selectRelinearization(bool slice, bool budget);
  std::size_t climb(int v);
  bool overThreshold(int v) const;
  bool hasPending() const;
  // factorization = partial
  std::vector<int> relinearizePartial(bool slice, bool budget, std::size_t& count);
  bool refactor(const std::vector<int>& changed, bool all);
  bool mergeNewComponents();
  void rebuildCholesky();
  void assembleColumn(int j, ColumnAccumulator& acc) const;
  void backSubstitute(Before& before, UpdateResult& result);
  // factorization = full (the previous behaviour)
  UpdateResult updateFull(Before& before);
  std::size_t relinearize(bool slice);
  bool solveStep(Before& before, UpdateResult& result);
  void linearizeFactor(std::size_t f);

  IncrementalParams params_;
  PoseGraph graph_;                   ///< structure + current estimates (lin ⊞ Δ)
  std::vector<Variable> lin_;         ///< linearisation points
  std::vector<Eigen::VectorXd> delta_;
  std::vector<Linearization> cache_;  ///< per factor, at lin_
  std::vector<double> weight_;        ///< per factor IRLS weight, at lin_
  std::vector<double> factor_chi2_;   ///< per factor, at the current estimates
  double chi2_sum_ = 0;
  std::vector<std::vector<int>> var_factors_;
  std::size_t first_new_var_ = 0, first_new_factor_ = 0;  ///< added since the last update()
  std::unique_ptr<System> system_;    ///< full: Hessian + factorisation, rebuilt on structural change
  // partial
  std::unique_ptr<IncrementalCholesky> chol_;
  std::size_t chol_vars_ = 0, chol_factors_ = 0;  ///< variables / factors already in chol_
  bool rebuild_ = true;
  Components components_;
  std::vector<int> candidates_;        ///< variables whose Δ changed since they were last re-linearised
  std::vector<char> is_candidate_;
  std::vector<int> deferred_;          ///< over the threshold, left for later by max_update_columns
  std::size_t slice_cursor_ = 0;       ///< next variable of the spread full re-linearisation
  std::vector<int> cmark_, tentative_; ///< budget: columns already in this update's re-eliminated set
  int cstamp_ = 0;
  std::vector<int> relinearized_log_;  ///< variables re-linearised during the current update()
  std::vector<int> mark_;              ///< scratch stamps per variable / factor
  std::vector<int> fmark_;
  int stamp_ = 0;
};

}  // namespace slamnav::backend
