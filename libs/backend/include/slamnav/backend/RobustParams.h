// Robust kernel per factor role ([robust] section): one kernel name and one
// width per role, e.g. loop_kernel = dcs, loop_kernel_width = 1.0.
#pragma once

#include <string>

#include "slamnav/backend/PoseGraph.h"
#include "slamnav/config/Field.h"

namespace slamnav::backend {

struct RobustParams {
  std::string odometry_kernel = "none";
  double odometry_kernel_width = 1.0;
  std::string loop_kernel = "none";
  double loop_kernel_width = 1.0;
  std::string prior_kernel = "none";
  double prior_kernel_width = 1.0;
  std::string gnss_kernel = "none";
  double gnss_kernel_width = 3.0;

  template <class V>
  void visit(V& v) {
    const config::Choices kernels{robustKernelNames()};
    v.field("odometry_kernel", odometry_kernel, "none, huber, cauchy or dcs", kernels);
    v.field("odometry_kernel_width", odometry_kernel_width, "kernel width in sqrt(chi2) units (dcs: phi)",
            config::positive());
    v.field("loop_kernel", loop_kernel, "kernel of loop closures", kernels);
    v.field("loop_kernel_width", loop_kernel_width, "width for loop closures", config::positive());
    v.field("prior_kernel", prior_kernel, "kernel of pose priors", kernels);
    v.field("prior_kernel_width", prior_kernel_width, "width for priors", config::positive());
    v.field("gnss_kernel", gnss_kernel, "kernel of GNSS position factors", kernels);
    v.field("gnss_kernel_width", gnss_kernel_width, "width for GNSS factors", config::positive());
  }
  void validate() const {}

  /// The kernel for a factor of `role` (nullptr: plain least squares).
  std::shared_ptr<const RobustKernel> kernelFor(FactorRole role) const;
};

/// Set every factor's kernel from `params` by its role.
void applyRobustKernels(PoseGraph& graph, const RobustParams& params);

}  // namespace slamnav::backend
