// Motion compensation of a sweep: every point is moved from the base pose at
// its own capture time to the base pose at the sweep's reference stamp, using
// the motion of the base during the sweep (IMU samples, or constant velocity).
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "slamnav/odometry3d/Cloud3.h"

namespace slamnav::odometry3d {

/// T_ref_base(t): pose of the base at time t (relative to the sweep stamp)
/// in the base frame at the stamp.
class SweepMotion {
 public:
  SweepMotion() = default;  ///< identity: no motion
  /// Constant body-frame linear velocity `v_mps` and angular velocity `w_radps`
  /// (the twist is integrated exactly: T(t) = exp(t * [v, w])).
  static SweepMotion constantVelocity(const Eigen::Vector3d& v_mps, const Eigen::Vector3d& w_radps);
  /// Poses at increasing times (e.g. integrated gyro + velocity between IMU
  /// samples); interpolated (slerp/lerp) between samples, extrapolated with the
  /// nearest segment's velocity outside. Throws std::invalid_argument when the
  /// sizes differ, fewer than one sample is given or times do not increase.
  static SweepMotion fromSamples(std::vector<double> t_s, std::vector<Eigen::Isometry3d> T_ref_t);

  Eigen::Isometry3d at(double t_s) const;  ///< T_ref_base(t)

 private:
  bool samples_ = false;
  Eigen::Matrix<double, 6, 1> twist_ = Eigen::Matrix<double, 6, 1>::Zero();  ///< (v, w)
  std::vector<double> t_s_;
  std::vector<Eigen::Isometry3d> T_;
};

/// SE(3) exponential of a twist (v, w) (Barfoot, State Estimation, eq. 7.86).
Eigen::Isometry3d expSe3(const Eigen::Matrix<double, 6, 1>& twist);
/// Its inverse: the twist (v, w) with expSe3(logSe3(T)) = T.
Eigen::Matrix<double, 6, 1> logSe3(const Eigen::Isometry3d& T);

/// Every point expressed in the base frame at `cloud.stamp_s`: p' = T_ref_base(t_i) p_i.
/// The cloud must carry per-point time (see assignTimesByAzimuth); throws
/// std::invalid_argument otherwise, or when time_s and xyz differ in size.
Cloud3 deskew(const Cloud3& cloud_in_base, const SweepMotion& motion);

/// Every point expressed in the base frame at `cloud.stamp_s + reference_time_s`:
/// p' = T_ref_base(t_ref)^-1 T_ref_base(t_i) p_i; the result's stamp_s is that
/// time and its time_s are 0. Referring a sweep to its middle (sweepMidTime) makes
/// the registered pose insensitive to an error of the twist (it only bends the
/// sweep symmetrically); referring it to its start moves the registered pose by
/// twist error x half the sweep, which a twist estimated from those poses feeds
/// back (an undamped two-sweep oscillation). See README "Deskew convention".
Cloud3 deskew(const Cloud3& cloud_in_base, const SweepMotion& motion, double reference_time_s);

/// (min + max) / 2 of the per-point times (0 without times): the sweep's middle, relative to its stamp.
double sweepMidTime(const Cloud3& cloud);

/// Per-point times for a spinning lidar that gives none: time from the azimuth
/// of each point in the sensor frame, a sweep of `sweep_period_s` that ends at
/// the stamp (t in [-period, 0]) starting at the first point's azimuth,
/// turning counter-clockwise (`clockwise` = false) or clockwise (Velodyne).
Cloud3 assignTimesByAzimuth(const Cloud3& cloud_in_sensor, double sweep_period_s, bool clockwise);

}  // namespace slamnav::odometry3d
