// The Gauss–Newton system H δ = −g of a graph, stored as a full symmetric
// compressed-column matrix whose pattern is built once from the factor
// structure; each factor then adds its blocks Jᵢᵀ w Ω Jⱼ in place through
// precomputed offsets (no triplets, no per-iteration allocation).
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <vector>

#include "slamnav/backend/PoseGraph.h"

namespace slamnav::backend {

class BlockHessian {
 public:
  /// `held[v]` marks variables held constant (not part of the system).
  BlockHessian(const PoseGraph& graph, const std::vector<bool>& held);
  /// Same, with the free variables laid out in `order` (each free variable once, e.g.
  /// fillReducingOrder()): H is then already in elimination order.
  BlockHessian(const PoseGraph& graph, const std::vector<bool>& held, const std::vector<int>& order);

  int size() const { return n_; }
  int offset(int var) const { return offset_[var]; }  ///< -1 when held
  void setZero();
  /// Add factor `f`'s linearisation with IRLS weight `w`.
  void add(std::size_t f, const Linearization& lin, const Information& omega, double w);

  Eigen::SparseMatrix<double>& matrix() { return H_; }
  const Eigen::SparseMatrix<double>& matrix() const { return H_; }
  const Eigen::VectorXd& gradient() const { return g_; }  ///< Σ Jᵀ w Ω r
  Eigen::VectorXd diagonal() const;
  void setDiagonal(const Eigen::VectorXd& d);

 private:
  int n_ = 0;
  std::vector<int> offset_, dim_;
  std::vector<int> col_nnz_;            ///< per variable: entries in each of its scalar columns
  std::vector<int> diag_index_;         ///< value index of H(k, k)
  std::vector<int> fstart_, fvars_;     ///< factor f's variable indices: fvars_[fstart_[f] .. fstart_[f + 1])
  std::vector<int> bstart_, fblock_;    ///< factor f's value index of block (a, b), a-major, -1 if held
  Eigen::SparseMatrix<double> H_;
  Eigen::VectorXd g_;
};

}  // namespace slamnav::backend
