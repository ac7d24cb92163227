#include "slamnav/odometry/IcpMatcher.h"

#include "GaussNewton.h"

namespace slamnav::odometry {

MatchResult IcpMatcher::match(const Points2& source, const MatchTarget& target, const common::Pose2& guess,
                              double max_correspondence_m) const {
  if (source.size() < 3 || target.size() < 3) {
    MatchResult r;
    r.T_target_source = guess;
    r.status = MatchStatus::TooFewPoints;
    return r;
  }
  const double tau = max_correspondence_m > 0 ? max_correspondence_m : params_.max_correspondence_m;
  const double kernel_scale = params_.kernel_scale_m > 0 ? params_.kernel_scale_m : tau / 3.0;
  const double lever_m = detail::rmsRadius(source);
  // Per source point, its last nearest-neighbour search: most of them still
  // answer the next iteration's query (the pose moves little after the first).
  NearestMemos* memo = &detail::threadMemo(source, target);
  const detail::GnOutcome gn = detail::runGaussNewton(guess, params_, lever_m, [&](const common::Pose2& T) {
    return detail::icpSystem(source, target, T, tau, kernel_scale, params_, point_to_line_, memo);
  });
  return detail::finishMatch(source, target, guess, gn, params_);
}

}  // namespace slamnav::odometry
