// The one place where [matcher] method picks a strategy.
#include <stdexcept>

#include "slamnav/odometry/HybridMatcher.h"

namespace slamnav::odometry {

std::unique_ptr<ScanMatcher> makeScanMatcher(const MatcherParams& params) {
  if (params.method == "icp_point_to_point") return std::make_unique<IcpMatcher>(params, false);
  if (params.method == "icp_point_to_line") return std::make_unique<IcpMatcher>(params, true);
  if (params.method == "ndt") return std::make_unique<NdtMatcher>(params);
  if (params.method == "hybrid") return std::make_unique<HybridMatcher>(params);
  throw std::invalid_argument("unknown scan matcher '" + params.method + "'");
}

}  // namespace slamnav::odometry
