#include "slamnav/odometry/HybridMatcher.h"

#include <cmath>

namespace slamnav::odometry {

MatchResult HybridMatcher::match(const Points2& source, const MatchTarget& target, const common::Pose2& guess,
                                 double max_correspondence_m) const {
  const MatchResult coarse = coarse_.match(source, target, guess, max_correspondence_m);
  // The coarse stage may stop early on its iteration budget: its pose still seeds the fine stage.
  const common::Pose2 seed = coarse.status == MatchStatus::MaxIterations || coarse.success() ? coarse.T_target_source
                                                                                             : guess;
  MatchResult fine = fine_.match(source, target, seed, max_correspondence_m);
  fine.iterations += coarse.iterations;
  const double window = params_.hybrid_rotation_window_deg * M_PI / 180.0;
  if (fine.success() && std::abs(common::wrapAngle(fine.T_target_source.yaw - seed.yaw)) > window) {
    if (coarse.success()) return coarse;
    fine.status = MatchStatus::RotationWindowExceeded;
  }
  if (!fine.success() && coarse.success()) return coarse;
  return fine;
}

}  // namespace slamnav::odometry
