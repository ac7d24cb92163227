// The one place where [matcher] method picks a strategy.
#include <stdexcept>

#include "slamnav/odometry/FineStageMatcher.h"
#include "slamnav/odometry/HybridMatcher.h"

namespace slamnav::odometry {

namespace {
std::unique_ptr<ScanMatcher> makeBase(const MatcherParams& params) {
  if (params.method == "icp_point_to_point") return std::make_unique<IcpMatcher>(params, false);
  if (params.method == "icp_point_to_line") return std::make_unique<IcpMatcher>(params, true);
  if (params.method == "ndt") return std::make_unique<NdtMatcher>(params);
  if (params.method == "hybrid") return std::make_unique<HybridMatcher>(params);
  throw std::invalid_argument("unknown scan matcher '" + params.method + "'");
}
}  // namespace

std::unique_ptr<ScanMatcher> makeScanMatcher(const MatcherParams& params) {
  std::unique_ptr<ScanMatcher> m = makeBase(params);
  if (params.fine_correspondence_m <= 0) return m;
  return std::make_unique<FineStageMatcher>(std::move(m), params.max_correspondence_m, params.fine_correspondence_m);
}

}  // namespace slamnav::odometry
