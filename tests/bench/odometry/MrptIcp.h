// The peer: MRPT's own mrpt::slam::CICP (the class icp-slam uses), fed the same
// preprocessed points and the same initial guess as our matchers.
#pragma once

#include <string>

#include "slamnav/odometry/Scan.h"

namespace slamnav::bench {

struct PeerResult {
  common::Pose2 T_target_source;
  double goodness = 0;  ///< CICP's fraction of paired points
  int iterations = 0;
};

/// algorithm: "lm" (icp-slam_demo_LM.ini's [ICP] section) or "classic" (same thresholds, icpClassic).
PeerResult mrptIcp(const odometry::Points2& source, const odometry::Points2& target, const common::Pose2& guess,
                   const std::string& algorithm);

}  // namespace slamnav::bench
