#include "slamnav/odometry/FineStageMatcher.h"

namespace slamnav::odometry {

MatchResult FineStageMatcher::match(const Points2& source, const MatchTarget& target, const common::Pose2& guess,
                                    double max_correspondence_m) const {
  const double tau = max_correspondence_m > 0 ? max_correspondence_m : default_m_;
  MatchResult coarse = inner_->match(source, target, guess, tau);
  if (!coarse.success() || tau <= fine_m_) return coarse;
  MatchResult fine = inner_->match(source, target, coarse.T_target_source, fine_m_);
  if (!fine.success()) return coarse;
  fine.iterations += coarse.iterations;
  return fine;
}

}  // namespace slamnav::odometry
