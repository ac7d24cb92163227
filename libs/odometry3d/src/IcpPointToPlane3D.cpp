#include "slamnav/odometry3d/IcpPointToPlane3D.h"

#include "GaussNewton3D.h"

namespace slamnav::odometry3d {

Registration3DResult IcpPointToPlane3D::align(const Cloud3& source, const Target3D& target,
                                              const Eigen::Isometry3d& guess, const AlignOptions& opt) const {
  if (source.size() < std::size_t(p_.min_correspondences) || target.empty()) {
    Registration3DResult r;
    r.T_target_source = guess;
    r.termination = termination::kTooFewPoints;
    return r;
  }
  const double max_dist = opt.max_correspondence_m > 0 ? opt.max_correspondence_m : p_.max_correspondence_m;
  const double kscale = p_.kernel_scale_m > 0 ? p_.kernel_scale_m : max_dist / 3.0;
  const double L = detail::rmsRadius(source.xyz);
  const detail::GnOutcome gn = detail::runGaussNewton(guess, p_, p_.max_iterations, L, opt, [&](const Eigen::Isometry3d& T) {
    return detail::icpSystem(source.xyz, target, T, max_dist, p_.kernel, kscale, p_.point_to_point_weight,
                             p_.degeneracy_min_support > 0);
  });
  return detail::finish(source, target, guess, gn, p_);
}

}  // namespace slamnav::odometry3d
