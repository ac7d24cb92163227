// Coarse-to-fine pairing: any matcher converged with a wide pairing distance
// (the odometry's adaptive threshold, up to metres after a bad prior) is run
// again from its result with pairs only within [matcher] fine_correspondence_m.
// Why: with a wide pairing distance the points the local map does not have yet
// (the new corridor seen when turning a corner, the far wall of a junction)
// pair with whatever map point lies within reach and pull the solution — on
// CARMEN Seattle such scans converged 1.5-1.8 deg off in yaw (one basin, from any
// start within +-6 deg), and the same ICP from that pose with pairs within
// 0.2-0.3 m lands within 0.1-0.4 deg of the ground truth.
#pragma once

#include <memory>

#include "slamnav/odometry/ScanMatcher.h"

namespace slamnav::odometry {

class FineStageMatcher : public ScanMatcher {
 public:
  /// `inner` does both stages; `fine_correspondence_m` > 0.
  FineStageMatcher(std::unique_ptr<ScanMatcher> inner, double default_correspondence_m,
                   double fine_correspondence_m)
      : inner_(std::move(inner)), default_m_(default_correspondence_m), fine_m_(fine_correspondence_m) {}
  /// The coarse result when it failed or already paired within the fine distance,
  /// else the fine stage's result when that passes every gate (iterations of both),
  /// else the coarse one.
  MatchResult match(const Points2& source, const MatchTarget& target, const common::Pose2& guess,
                    double max_correspondence_m = 0.0) const override;
  std::string name() const override { return inner_->name() + "+fine"; }

 private:
  std::unique_ptr<ScanMatcher> inner_;
  double default_m_, fine_m_;
};

}  // namespace slamnav::odometry
