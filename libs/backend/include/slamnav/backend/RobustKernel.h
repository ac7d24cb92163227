// Robust kernels ρ(s) of a factor's χ² s = rᵀΩr, applied by iteratively
// reweighted least squares (weight ρ'(s)). One INI key per factor role picks
// the kernel (makeRobustKernel); "none" keeps plain least squares.
#pragma once

#include <memory>
#include <string>
#include <vector>

namespace slamnav::backend {

struct RobustValue {
  double rho = 0;     ///< ρ(s), the robust cost of the factor
  double weight = 1;  ///< ρ'(s), its IRLS weight
};

class RobustKernel {
 public:
  explicit RobustKernel(double width) : width_(width) {}
  virtual ~RobustKernel() = default;
  virtual const char* name() const = 0;
  virtual RobustValue evaluate(double chi2) const = 0;
  double width() const { return width_; }

 protected:
  double width_;
};

/// Huber: quadratic up to |r|_Ω = width, linear beyond.
class HuberKernel : public RobustKernel {
 public:
  using RobustKernel::RobustKernel;
  const char* name() const override { return "huber"; }
  RobustValue evaluate(double s) const override;
};

/// Cauchy: ρ = c² log(1 + s/c²), width = c.
class CauchyKernel : public RobustKernel {
 public:
  using RobustKernel::RobustKernel;
  const char* name() const override { return "cauchy"; }
  RobustValue evaluate(double s) const override;
};

/// Dynamic Covariance Scaling (Agarwal et al., ICRA 2013, eq. 12): the closed
/// form of switchable constraints, scale = min(1, 2Φ/(Φ + s)), width = Φ.
class DcsKernel : public RobustKernel {
 public:
  using RobustKernel::RobustKernel;
  const char* name() const override { return "dcs"; }
  RobustValue evaluate(double s) const override;
};

/// The kernel names accepted by makeRobustKernel, "none" first.
const std::vector<std::string>& robustKernelNames();
/// nullptr for "none"; asserts on a name outside robustKernelNames() (the INI layer checks it).
std::shared_ptr<const RobustKernel> makeRobustKernel(const std::string& name, double width);

}  // namespace slamnav::backend
