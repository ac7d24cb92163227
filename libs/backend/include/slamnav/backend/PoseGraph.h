// A factor graph: variables keyed by Key, factors referring to them, and the
// robust kernel of each factor. Adding a factor checks it against the graph
// (unknown key, wrong variable kind, NaN or non-positive-definite information)
// and throws GraphError naming the factor: a bad noise model never reaches the
// solver (seed 000 §4.1).
#pragma once

#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "slamnav/backend/Factor.h"
#include "slamnav/backend/RobustKernel.h"
#include "slamnav/common/Error.h"

namespace slamnav::backend {

class GraphError : public common::Error {
 public:
  using common::Error::Error;
};

struct FactorEntry {
  std::shared_ptr<const Factor> factor;
  std::shared_ptr<const RobustKernel> kernel;  ///< nullptr: plain least squares
};

enum class InformationProblem { None, NotFinite, NotSymmetric, NotPositiveDefinite };
InformationProblem checkInformation(const Information& omega);
const char* describe(InformationProblem p);
/// Eigenvalues clamped to ≥ min_eigenvalue (for the "repair" input policy).
Information nearestPositiveDefinite(const Information& omega, double min_eigenvalue);

class PoseGraph {
 public:
  void addVariable(const Variable& v);  ///< GraphError on a duplicate key
  /// Returns the factor's index; GraphError (naming `label`, e.g. "line 17") when invalid.
  std::size_t addFactor(std::shared_ptr<const Factor> f, std::shared_ptr<const RobustKernel> kernel = nullptr,
                        const std::string& label = "");

  bool has(Key k) const { return index_.count(k) > 0; }
  int indexOf(Key k) const;  ///< -1 when absent
  const Variable& variable(Key k) const;
  const std::vector<Variable>& variables() const { return variables_; }
  const std::vector<FactorEntry>& factors() const { return factors_; }
  /// Replace all values (same keys, same order), e.g. with an optimiser's result.
  void setValues(const std::vector<Variable>& values);
  /// Replace the value of variable `index` (same key and kind).
  void setValue(int index, const Variable& value);
  void setKernel(std::size_t factor, std::shared_ptr<const RobustKernel> kernel);
  void setFixed(Key k, bool fixed);

  /// Σ rᵀΩr over all factors at `values` (defaults to the graph's own).
  double chi2() const { return chi2(variables_); }
  double chi2(const std::vector<Variable>& values) const;
  /// Variable pointers of factor `i` looked up in `values`.
  VariableRefs refs(std::size_t i, const std::vector<Variable>& values) const;
  /// Variable indices of factor `i`.
  const std::vector<int>& factorVariables(std::size_t i) const { return factor_vars_[i]; }

 private:
  std::vector<Variable> variables_;
  std::unordered_map<Key, int> index_;
  std::vector<FactorEntry> factors_;
  std::vector<std::vector<int>> factor_vars_;
};

}  // namespace slamnav::backend
