// Graph container and the checks that keep bad input away from the solver.
#include "slamnav/backend/PoseGraph.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cassert>

namespace slamnav::backend {

const char* roleName(FactorRole role) {
  switch (role) {
    case FactorRole::Odometry: return "odometry";
    case FactorRole::LoopClosure: return "loop";
    case FactorRole::Prior: return "prior";
    case FactorRole::Gnss: return "gnss";
    case FactorRole::Imu: return "imu";
    case FactorRole::Other: return "other";
  }
  return "?";
}

InformationProblem checkInformation(const Information& omega) {
  if (!omega.allFinite()) return InformationProblem::NotFinite;
  const double scale = std::max(1.0, omega.cwiseAbs().maxCoeff());
  if ((omega - omega.transpose()).cwiseAbs().maxCoeff() > 1e-9 * scale) return InformationProblem::NotSymmetric;
  const Eigen::MatrixXd dense = omega;
  Eigen::LLT<Eigen::MatrixXd> llt(dense);
  if (llt.info() != Eigen::Success) return InformationProblem::NotPositiveDefinite;
  return InformationProblem::None;
}

const char* describe(InformationProblem p) {
  switch (p) {
    case InformationProblem::None: return "ok";
    case InformationProblem::NotFinite: return "information matrix has NaN or infinite entries";
    case InformationProblem::NotSymmetric: return "information matrix is not symmetric";
    case InformationProblem::NotPositiveDefinite: return "information matrix is not positive definite";
  }
  return "?";
}

Information nearestPositiveDefinite(const Information& omega, double min_eigenvalue) {
  const Eigen::MatrixXd sym = 0.5 * (Eigen::MatrixXd(omega) + Eigen::MatrixXd(omega).transpose());
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(sym);
  const Eigen::VectorXd ev = es.eigenvalues().cwiseMax(min_eigenvalue);
  return es.eigenvectors() * ev.asDiagonal() * es.eigenvectors().transpose();
}

void PoseGraph::addVariable(const Variable& v) {
  if (index_.count(v.key)) throw GraphError("duplicate variable id " + v.key.str());
  if (v.kind == VariableKind::Euclidean && (v.dim() == 0 || v.dim() > kMaxVariableDim))
    throw GraphError("variable " + v.key.str() + " has unsupported dimension " + std::to_string(v.dim()));
  index_.emplace(v.key, static_cast<int>(variables_.size()));
  variables_.push_back(v);
}

std::size_t PoseGraph::addFactor(std::shared_ptr<const Factor> f, std::shared_ptr<const RobustKernel> kernel,
                                 const std::string& label) {
  const std::string who = std::string(f->typeName()) + " factor #" + std::to_string(factors_.size()) +
                          (label.empty() ? "" : " (" + label + ")");
  if (f->keys().empty() || f->keys().size() > static_cast<std::size_t>(kMaxFactorKeys))
    throw GraphError(who + ": unsupported number of variables");
  std::vector<int> vars;
  for (std::size_t i = 0; i < f->keys().size(); ++i) {
    const int idx = indexOf(f->keys()[i]);
    if (idx < 0) throw GraphError(who + ": refers to unknown variable " + f->keys()[i].str());
    if (variables_[idx].kind != f->expectedKind(i))
      throw GraphError(who + ": variable " + f->keys()[i].str() + " has the wrong kind");
    vars.push_back(idx);
  }
  if (f->keys().size() == 2 && f->keys()[0] == f->keys()[1])
    throw GraphError(who + ": connects variable " + f->keys()[0].str() + " to itself");
  const InformationProblem p = checkInformation(f->information());
  if (p != InformationProblem::None) throw GraphError(who + ": " + describe(p));
  factors_.push_back({std::move(f), std::move(kernel)});
  factor_vars_.push_back(std::move(vars));
  return factors_.size() - 1;
}

int PoseGraph::indexOf(Key k) const {
  const auto it = index_.find(k);
  return it == index_.end() ? -1 : it->second;
}

const Variable& PoseGraph::variable(Key k) const {
  const int i = indexOf(k);
  if (i < 0) throw GraphError("unknown variable " + k.str());
  return variables_[i];
}

void PoseGraph::setValues(const std::vector<Variable>& values) {
  assert(values.size() == variables_.size());
  variables_ = values;
}

void PoseGraph::setValue(int index, const Variable& value) {
  assert(variables_.at(index).key == value.key && variables_[index].kind == value.kind);
  variables_[index] = value;
}

void PoseGraph::setKernel(std::size_t factor, std::shared_ptr<const RobustKernel> kernel) {
  factors_.at(factor).kernel = std::move(kernel);
}

void PoseGraph::setFixed(Key k, bool fixed) {
  const int i = indexOf(k);
  if (i < 0) throw GraphError("cannot fix unknown variable " + k.str());
  variables_[i].fixed = fixed;
}

VariableRefs PoseGraph::refs(std::size_t i, const std::vector<Variable>& values) const {
  VariableRefs r{};
  const auto& vars = factor_vars_[i];
  for (std::size_t k = 0; k < vars.size(); ++k) r[k] = &values[vars[k]];
  return r;
}

double PoseGraph::chi2(const std::vector<Variable>& values) const {
  double sum = 0;
  for (std::size_t i = 0; i < factors_.size(); ++i) sum += factors_[i].factor->chi2(refs(i, values));
  return sum;
}

}  // namespace slamnav::backend
