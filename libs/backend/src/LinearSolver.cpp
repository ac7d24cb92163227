// Eigen simplicial LDLᵀ and (optional) CHOLMOD supernodal Cholesky.
#include "slamnav/backend/LinearSolver.h"

#include <Eigen/SparseCholesky>
#include <cassert>
#ifdef SLAMNAV_HAVE_CHOLMOD
#include <Eigen/CholmodSupport>
#endif

namespace slamnav::backend {
namespace {

/// Any Eigen sparse Cholesky (simplicial LDLᵀ, CHOLMOD supernodal) behind LinearSolver.
template <class Impl>
class SparseSolver : public LinearSolver {
 public:
  explicit SparseSolver(const char* name) : name_(name) {}
  Impl& impl() { return impl_; }
  const char* name() const override { return name_; }
  void analyze(const Eigen::SparseMatrix<double>& H) override { impl_.analyzePattern(H); }
  bool factorize(const Eigen::SparseMatrix<double>& H) override {
    impl_.factorize(H);
    return impl_.info() == Eigen::Success;
  }
  Eigen::VectorXd solve(const Eigen::VectorXd& rhs) const override { return impl_.solve(rhs); }
  Eigen::MatrixXd solve(const Eigen::MatrixXd& rhs) const override { return impl_.solve(rhs); }

 private:
  const char* name_;
  Impl impl_;
};

}  // namespace

const std::vector<std::string>& linearSolverNames() {
  static const std::vector<std::string> names{"auto", "eigen_ldlt", "cholmod"};
  return names;
}

bool haveCholmod() {
#ifdef SLAMNAV_HAVE_CHOLMOD
  return true;
#else
  return false;
#endif
}

std::unique_ptr<LinearSolver> makeLinearSolver(const std::string& name, int max_block_dim) {
  using Ldlt = Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower, Eigen::AMDOrdering<int>>;
#ifdef SLAMNAV_HAVE_CHOLMOD
  // Supernodal pays off for 6×6 blocks; for planar graphs simplicial LDLᵀ is faster.
  if (name == "cholmod" || (name == "auto" && max_block_dim > 3)) {
    auto solver = std::make_unique<SparseSolver<Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>, Eigen::Lower>>>("cholmod");
    auto& c = solver->impl().cholmod();
    c.nmethods = 1;
    c.method[0].ordering = CHOLMOD_AMD;
    c.postorder = 1;
    c.print = 0;  // failures are returned (factorize() == false), not printed
    return solver;
  }
#endif
  assert(name == "eigen_ldlt" || name == "auto" || name == "cholmod");
  return std::make_unique<SparseSolver<Ldlt>>("eigen_ldlt");
}

}  // namespace slamnav::backend
