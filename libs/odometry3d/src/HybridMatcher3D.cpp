#include "slamnav/odometry3d/HybridMatcher3D.h"

#include <cmath>

namespace slamnav::odometry3d {

Registration3DResult HybridMatcher3D::align(const Cloud3& source, const Target3D& target,
                                            const Eigen::Isometry3d& guess, const AlignOptions& opt) const {
  // 1. NDT from the guess (wide basin), with the prior.
  const Registration3DResult coarse = ndt_.align(source, target, guess, opt);
  if (coarse.termination == termination::kTooFewPoints) return coarse;
  const Eigen::Isometry3d start = coarse.converged ? coarse.T_target_source : guess;
  // 2. Point-to-plane ICP from there; degenerate directions stay at `start`,
  // which NDT already kept at the guess along them.
  AlignOptions fine_opt;
  fine_opt.max_correspondence_m = opt.max_correspondence_m;
  Registration3DResult fine = icp_.align(source, target, start, fine_opt);
  fine.iterations += coarse.iterations;
  // 3. The seed's rotation window around the coarse result.
  const double turned = Eigen::AngleAxisd(start.rotation().transpose() * fine.T_target_source.rotation()).angle();
  if (fine.converged && turned > p_.hybrid_rotation_window_deg * M_PI / 180.0) {
    fine.converged = false;
    fine.termination = termination::kRotationWindowExceeded;
  }
  return fine;
}

}  // namespace slamnav::odometry3d
