// Robust kernels as IRLS weights w(r) (Zhang, "Parameter estimation
// techniques", IVC 1997, table 1); r is a residual norm, k the scale.
#pragma once

#include <string>

namespace slamnav::odometry {

enum class KernelType { None, Huber, Cauchy, GemanMcClure, Tukey };

KernelType kernelFromString(const std::string& name);

struct RobustKernel {
  KernelType type = KernelType::None;
  double scale = 1.0;
  double weight(double r) const {
    const double a = r < 0 ? -r : r;
    const double u = a / scale;
    switch (type) {
      case KernelType::None: return 1.0;
      case KernelType::Huber: return a <= scale ? 1.0 : scale / a;
      case KernelType::Cauchy: return 1.0 / (1.0 + u * u);
      case KernelType::GemanMcClure: { const double d = 1.0 + u * u; return 1.0 / (d * d); }
      case KernelType::Tukey: { if (u >= 1.0) return 0.0; const double d = 1.0 - u * u; return d * d; }
    }
    return 1.0;
  }
};

}  // namespace slamnav::odometry
