// Sparse symmetric positive-definite solvers behind one small interface:
// "eigen_ldlt" (Eigen's simplicial LDLᵀ, AMD fill-reducing ordering) and
// "cholmod" (SuiteSparse supernodal Cholesky, when built with it). The
// symbolic analysis is done once per sparsity pattern, the numeric
// factorisation once per solve.
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <memory>
#include <string>
#include <vector>

namespace slamnav::backend {

class LinearSolver {
 public:
  virtual ~LinearSolver() = default;
  virtual const char* name() const = 0;
  /// Symbolic analysis (ordering, elimination tree) of H's pattern.
  virtual void analyze(const Eigen::SparseMatrix<double>& H) = 0;
  /// Numeric factorisation; false when H is not positive definite.
  virtual bool factorize(const Eigen::SparseMatrix<double>& H) = 0;
  virtual Eigen::VectorXd solve(const Eigen::VectorXd& rhs) const = 0;
  virtual Eigen::MatrixXd solve(const Eigen::MatrixXd& rhs) const = 0;
};

/// Names accepted by makeLinearSolver. "auto" picks cholmod (when built with
/// it) for systems with blocks larger than 3 (SE(3)), eigen_ldlt otherwise.
const std::vector<std::string>& linearSolverNames();
bool haveCholmod();
std::unique_ptr<LinearSolver> makeLinearSolver(const std::string& name, int max_block_dim);
/// The solver "auto" resolves to ("eigen_ldlt" or "cholmod").
std::string resolveLinearSolver(const std::string& name, int max_block_dim);
/// For an H that is already in a fill-reducing order (BlockHessian built with
/// fillReducingOrder()): factorised as given — no ordering in analyze(), no
/// permuted copy in factorize(); eigen_ldlt reads only H's upper triangle.
std::unique_ptr<LinearSolver> makePreorderedLinearSolver(const std::string& name, int max_block_dim);

}  // namespace slamnav::backend
