// The seed's hybrid: NDT for the coarse basin, then point-to-line ICP for the
// fine fit, which must stay within a rotation window of the NDT pose, and a
// fitness gate on the result. Falls back to the NDT pose when the fine stage
// fails but NDT passed its gates.
#pragma once

#include "slamnav/odometry/IcpMatcher.h"
#include "slamnav/odometry/NdtMatcher.h"

namespace slamnav::odometry {

class HybridMatcher : public ScanMatcher {
 public:
  explicit HybridMatcher(const MatcherParams& params)
      : params_(params), coarse_(params), fine_(params, /*point_to_line=*/true) {}
  MatchResult match(const Points2& source, const MatchTarget& target, const common::Pose2& guess,
                    double max_correspondence_m = 0.0) const override;
  std::string name() const override { return "hybrid"; }

 private:
  MatcherParams params_;
  NdtMatcher coarse_;
  IcpMatcher fine_;
};

}  // namespace slamnav::odometry
