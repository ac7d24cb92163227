#include "slamnav/odometry3d/LidarOdometry3D.h"

#include <algorithm>
#include <cmath>

#include "slamnav/odometry3d/Deskew.h"

namespace slamnav::odometry3d {

LidarOdometry3D::LidarOdometry3D(const LidarOdometry3DParams& p)
    : p_(p), matcher_(makeRegistration3D(p.matcher)), map_(p.local_map) {}

double LidarOdometry3D::pairingDistance() const {
  if (error_count_ == 0) return p_.initial_threshold_m;
  return std::clamp(3.0 * std::sqrt(error_sum2_ / error_count_), p_.min_threshold_m, p_.max_threshold_m);
}

void LidarOdometry3D::adaptThreshold(const Eigen::Isometry3d& predicted, const Eigen::Isometry3d& estimated) {
  // KISS-ICP eq. (4): how far a point at the sweep's range moved between the
  // prediction and the estimate; only from frames that really moved.
  const Eigen::Isometry3d motion = T_odom_base_.inverse() * estimated;
  if (motion.translation().norm() < p_.min_motion_m) return;
  const Eigen::Isometry3d dev = predicted.inverse() * estimated;
  const double theta = Eigen::AngleAxisd(dev.rotation()).angle();
  const double e = 2.0 * p_.threshold_range_m * std::sin(0.5 * theta) + dev.translation().norm();
  error_sum2_ += e * e;
  ++error_count_;
}

Eigen::Isometry3d LidarOdometry3D::predictConstantVelocity(double stamp_s) const {
  if (!last_stamp_s_) return T_odom_base_;
  const double dt = stamp_s - *last_stamp_s_;
  const double s = (last_dt_s_ > 0 && dt > 0) ? std::min(dt / last_dt_s_, 3.0) : 1.0;
  return T_odom_base_ * expSe3(s * logSe3(last_delta_));
}

Registration3DResult LidarOdometry3D::update(const Cloud3& cloud, const Eigen::Isometry3d& predicted,
                                             const Matrix6d& prior_information) {
  Registration3DResult r;
  r.T_target_source = predicted;
  // 1. The first sweep starts the map at the prediction.
  if (map_.empty()) {
    r.termination = termination::kFirstFrame;
    r.converged = true;
  } else {
    // 2. Register against the local map within the adaptive pairing distance.
    AlignOptions opt;
    opt.prior_information = prior_information;
    opt.max_correspondence_m = pairingDistance();
    // A wide-basin start (off by default): yaw / x / y around the prediction.
    if (p_.guess_search_when == "always" || last_trouble_) {
      last_search_ = searchGuess3D(cloud, map_.target(), predicted, p_.guess_search);
    } else {
      last_search_ = GuessSearch3DResult{};
      last_search_.T_target_source = predicted;
    }
    r = matcher_->align(cloud, map_.target(), last_search_.T_target_source, opt);
    last_trouble_ = !r.converged || r.degenerate || r.termination == termination::kMaxIterations;
    if (!r.converged) r.T_target_source = predicted;
    // 3. Learn how wrong the prediction was.
    if (r.converged) adaptThreshold(predicted, r.T_target_source);
  }
  // 4. Motion model, then the bounded map.
  if (last_stamp_s_) {
    last_delta_ = T_odom_base_.inverse() * r.T_target_source;
    last_dt_s_ = cloud.stamp_s - *last_stamp_s_;
  }
  T_odom_base_ = r.T_target_source;
  last_stamp_s_ = cloud.stamp_s;
  if (r.converged || p_.insert_unregistered) map_.update(cloud, T_odom_base_);
  return r;
}

}  // namespace slamnav::odometry3d
