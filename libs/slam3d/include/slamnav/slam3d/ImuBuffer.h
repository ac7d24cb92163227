// The IMU samples of a run (base frame), with the time-alignment policy of
// seed 000 §2.1: a sample with a non-finite value or a stamp not after the
// previous one is dropped and counted; a gap longer than [imu]
// max_sample_gap_s is accepted but splits the stream, so no rotation
// prediction, deskew motion or preintegration factor spans it (the sweep falls
// back to constant velocity and the keyframes are tied by lidar odometry only).
// A sweep is covered when samples bracket [t0, t1] within imu_tolerance_s.
#pragma once

#include <Eigen/Geometry>
#include <deque>
#include <optional>
#include <string>
#include <vector>

#include "slamnav/imu/ImuParams.h"
#include "slamnav/imu/ImuTypes.h"
#include "slamnav/imu/PreintegratedImu.h"

namespace slamnav::slam3d {

struct ImuBufferStats {
  std::size_t accepted = 0;
  std::size_t dropped_non_increasing = 0;
  std::size_t dropped_non_finite = 0;
  std::size_t gaps = 0;           ///< accepted samples that ended a gap
  double largest_gap_s = 0;
};

class ImuBuffer {
 public:
  ImuBuffer(double max_gap_s, double tolerance_s) : max_gap_s_(max_gap_s), tolerance_s_(tolerance_s) {}

  /// Returns the problem (one line) when the sample was dropped or ended a gap.
  std::optional<std::string> add(const imu::ImuSample& s);
  /// Samples bracket [t0, t1] within the tolerance and no gap lies inside.
  bool covers(double t0_s, double t1_s) const;
  /// Rotation R_{t0}_{t} of the body from integrating (gyro - bias) from t0 to
  /// each of `times` (sorted, may lie before t0); requires covers().
  std::vector<Eigen::Matrix3d> rotationsAt(double t0_s, const std::vector<double>& times_s,
                                           const Eigen::Vector3d& gyro_bias) const;
  /// Preintegrated increments over [t0, t1] (end samples interpolated at the bounds); requires covers().
  imu::PreintegratedImu preintegrate(double t0_s, double t1_s, const imu::ImuNoiseParams& noise,
                                     const imu::ImuBias& bias) const;
  /// Samples within [t0, t1] (for static initialisation).
  std::vector<imu::ImuSample> samplesBetween(double t0_s, double t1_s) const;
  /// Forget samples older than t (keeps one before it for interpolation).
  void dropBefore(double t_s);
  bool empty() const { return samples_.empty(); }
  double firstStamp() const { return samples_.empty() ? 0.0 : samples_.front().stamp_s; }
  double lastStamp() const { return samples_.empty() ? 0.0 : samples_.back().stamp_s; }
  const ImuBufferStats& stats() const { return stats_; }

 private:
  imu::ImuSample interpolate(double t_s) const;
  std::size_t lowerIndex(double t_s) const;  ///< last sample with stamp <= t (0 if none)

  double max_gap_s_, tolerance_s_;
  std::deque<imu::ImuSample> samples_;
  std::deque<double> gap_ends_;  ///< stamps of samples that ended a gap
  ImuBufferStats stats_;
};

}  // namespace slamnav::slam3d
