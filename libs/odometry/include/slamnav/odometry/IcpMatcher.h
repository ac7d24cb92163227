// Iterative closest point with a k-d tree and a robust kernel, point-to-point
// (Besl & McKay 1992) or point-to-line (Censi, "An ICP variant using a
// point-to-line metric", ICRA 2008), solved by Gauss-Newton on SE(2).
#pragma once

#include "slamnav/odometry/ScanMatcher.h"

namespace slamnav::odometry {

class IcpMatcher : public ScanMatcher {
 public:
  IcpMatcher(const MatcherParams& params, bool point_to_line) : params_(params), point_to_line_(point_to_line) {}
  MatchResult match(const Points2& source, const MatchTarget& target, const common::Pose2& guess,
                    double max_correspondence_m = 0.0) const override;
  std::string name() const override { return point_to_line_ ? "icp_point_to_line" : "icp_point_to_point"; }

 private:
  MatcherParams params_;
  bool point_to_line_;
};

}  // namespace slamnav::odometry
