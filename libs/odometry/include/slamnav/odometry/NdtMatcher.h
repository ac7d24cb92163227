// 2D normal-distributions transform (Biber & Strasser, IROS 2003): maximise
// sum exp(-d^T C^-1 d / 2) over the four cells around each point, solved as
// iteratively reweighted Gauss-Newton on SE(2), coarse to fine (2 x cell, then
// cell). It has no pairing distance: max_correspondence_m is ignored (the cell
// size sets the basin).
#pragma once

#include "slamnav/odometry/ScanMatcher.h"

namespace slamnav::odometry {

class NdtMatcher : public ScanMatcher {
 public:
  explicit NdtMatcher(const MatcherParams& params, double cell_m = 0.0)
      : params_(params), cell_m_(cell_m > 0 ? cell_m : params.ndt_cell_m) {}
  MatchResult match(const Points2& source, const MatchTarget& target, const common::Pose2& guess,
                    double max_correspondence_m = 0.0) const override;
  std::string name() const override { return "ndt"; }

 private:
  MatcherParams params_;
  double cell_m_;
};

}  // namespace slamnav::odometry
