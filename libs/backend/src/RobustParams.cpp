#include "slamnav/backend/RobustParams.h"

namespace slamnav::backend {

std::shared_ptr<const RobustKernel> RobustParams::kernelFor(FactorRole role) const {
  switch (role) {
    case FactorRole::Odometry: return makeRobustKernel(odometry_kernel, odometry_kernel_width);
    case FactorRole::LoopClosure: return makeRobustKernel(loop_kernel, loop_kernel_width);
    case FactorRole::Prior: return makeRobustKernel(prior_kernel, prior_kernel_width);
    case FactorRole::Gnss: return makeRobustKernel(gnss_kernel, gnss_kernel_width);
    default: return nullptr;
  }
}

void applyRobustKernels(PoseGraph& graph, const RobustParams& params) {
  for (std::size_t f = 0; f < graph.factors().size(); ++f)
    graph.setKernel(f, params.kernelFor(graph.factors()[f].factor->role()));
}

}  // namespace slamnav::backend
