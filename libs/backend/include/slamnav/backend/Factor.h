// The factor interface: a residual r(x_1..x_k) with an information matrix Ω,
// χ² = rᵀΩr, and analytic Jacobians with respect to each variable's tangent
// (Variable::retract). New factor types (e.g. IMU preintegration, issue 3D)
// derive from Factor; the optimiser only uses this interface.
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "slamnav/backend/Variable.h"

namespace slamnav::backend {

constexpr int kMaxFactorDim = 15;
constexpr int kMaxFactorKeys = 6;

using Residual = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxFactorDim, 1>;
using Information = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxFactorDim, kMaxFactorDim>;
using JacobianBlock = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxFactorDim, kMaxVariableDim>;
using VariableRefs = std::array<const Variable*, kMaxFactorKeys>;

/// What a factor stands for; robust kernels are chosen per role from the INI.
enum class FactorRole { Odometry, LoopClosure, Prior, Gnss, Imu, Other };
const char* roleName(FactorRole role);

struct Linearization {
  Residual r;
  std::array<JacobianBlock, kMaxFactorKeys> J;  ///< J[i] = ∂r/∂δx_i (dim × var i dim)
};

/// rᵀΩr, unrolled for the 3- and 6-dimensional residuals of pose factors.
inline double quadraticForm(const Information& omega, const Residual& r) {
  if (r.size() == 3) return r.head<3>().dot(omega.topLeftCorner<3, 3>() * r.head<3>());
  if (r.size() == 6) return r.head<6>().dot(omega.topLeftCorner<6, 6>() * r.head<6>());
  return r.dot(omega * r);
}

class Factor {
 public:
  Factor(std::vector<Key> keys, Information information, FactorRole role)
      : keys_(std::move(keys)), information_(std::move(information)), role_(role) {}
  virtual ~Factor() = default;

  const std::vector<Key>& keys() const { return keys_; }
  const Information& information() const { return information_; }
  FactorRole role() const { return role_; }
  int dim() const { return static_cast<int>(information_.rows()); }

  virtual const char* typeName() const = 0;
  /// The variable kinds this factor expects, in key order.
  virtual VariableKind expectedKind(std::size_t key_index) const = 0;
  virtual Residual residual(const VariableRefs& vars) const = 0;
  virtual void linearize(const VariableRefs& vars, Linearization& out) const = 0;

  /// rᵀΩr at `vars`; factors may override it with a fixed-size evaluation (same value).
  virtual double chi2(const VariableRefs& vars) const { return quadraticForm(information_, residual(vars)); }

 private:
  std::vector<Key> keys_;
  Information information_;
  FactorRole role_;
};

}  // namespace slamnav::backend
