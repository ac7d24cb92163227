// Eigen simplicial LDLᵀ and (optional) CHOLMOD supernodal Cholesky.
#include "slamnav/backend/LinearSolver.h"

#include <Eigen/SparseCholesky>
#include <cassert>
#ifdef SLAMNAV_HAVE_CHOLMOD
#include <Eigen/CholmodSupport>
#endif

namespace slamnav::backend {
namespace {

template <class Impl>
class EigenSolver : public LinearSolver {
 public:
  explicit EigenSolver(const char* name) : name_(name) {}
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

#ifdef SLAMNAV_HAVE_CHOLMOD
/// CHOLMOD supernodal Cholesky with the ordering chosen by `ordering`.
class CholmodSolver : public LinearSolver {
 public:
  explicit CholmodSolver(int ordering) {
    auto& c = impl_.cholmod();
    c.nmethods = 1;
    c.method[0].ordering = ordering;
    c.postorder = 1;
    c.print = 0;  // failures are returned (factorize() == false), not printed
  }
  const char* name() const override { return "cholmod"; }
  void analyze(const Eigen::SparseMatrix<double>& H) override { impl_.analyzePattern(H); }
  bool factorize(const Eigen::SparseMatrix<double>& H) override {
    impl_.factorize(H);
    return impl_.info() == Eigen::Success;
  }
  Eigen::VectorXd solve(const Eigen::VectorXd& rhs) const override { return impl_.solve(rhs); }
  Eigen::MatrixXd solve(const Eigen::MatrixXd& rhs) const override { return impl_.solve(rhs); }

 private:
  Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>, Eigen::Lower> impl_;
};
#endif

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
  if (name == "cholmod" || (name == "auto" && max_block_dim > 3)) return std::make_unique<CholmodSolver>(CHOLMOD_AMD);
#endif
  assert(name == "eigen_ldlt" || name == "auto" || name == "cholmod");
  return std::make_unique<EigenSolver<Ldlt>>("eigen_ldlt");
}

}  // namespace slamnav::backend
