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

std::string resolveLinearSolver(const std::string& name, int max_block_dim) {
  assert(name == "eigen_ldlt" || name == "auto" || name == "cholmod");
#ifdef SLAMNAV_HAVE_CHOLMOD
  // Supernodal pays off for 6×6 blocks; for planar graphs simplicial LDLᵀ is faster.
  if (name == "cholmod" || (name == "auto" && max_block_dim > 3)) return "cholmod";
#endif
  (void)max_block_dim;
  return "eigen_ldlt";
}

namespace {

std::unique_ptr<LinearSolver> makeSolver(const std::string& name, int max_block_dim, bool preordered) {
#ifdef SLAMNAV_HAVE_CHOLMOD
  if (resolveLinearSolver(name, max_block_dim) == "cholmod") {
    auto solver = std::make_unique<SparseSolver<Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>, Eigen::Lower>>>("cholmod");
    auto& c = solver->impl().cholmod();
    c.nmethods = 1;
    c.method[0].ordering = CHOLMOD_AMD;  // also when preordered: its scalar AMD fills less than our block order here (sphere2500 factorisation 166 vs 231 ms)
    c.postorder = 1;
    c.print = 0;  // failures are returned (factorize() == false), not printed
    return solver;
  }
#else
  (void)max_block_dim;
#endif
  if (preordered)
    return std::make_unique<SparseSolver<Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Upper, Eigen::NaturalOrdering<int>>>>("eigen_ldlt");
  return std::make_unique<SparseSolver<Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower, Eigen::AMDOrdering<int>>>>("eigen_ldlt");
}

}  // namespace

std::unique_ptr<LinearSolver> makeLinearSolver(const std::string& name, int max_block_dim) {
  return makeSolver(name, max_block_dim, false);
}

std::unique_ptr<LinearSolver> makePreorderedLinearSolver(const std::string& name, int max_block_dim) {
  return makeSolver(name, max_block_dim, true);
}

}  // namespace slamnav::backend
