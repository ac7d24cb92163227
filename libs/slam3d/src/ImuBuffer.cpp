#include "slamnav/slam3d/ImuBuffer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "slamnav/imu/So3.h"

namespace slamnav::slam3d {

std::optional<std::string> ImuBuffer::add(const imu::ImuSample& s) {
  char buf[200];
  if (!std::isfinite(s.stamp_s) || !s.gyro_radps.allFinite() || !s.accel_mps2.allFinite()) {
    ++stats_.dropped_non_finite;
    std::snprintf(buf, sizeof buf, "IMU sample at %.6f s: non-finite value, dropped", s.stamp_s);
    return std::string(buf);
  }
  if (!samples_.empty() && s.stamp_s <= samples_.back().stamp_s) {
    ++stats_.dropped_non_increasing;
    std::snprintf(buf, sizeof buf, "IMU sample at %.6f s: not after the previous one (%.6f s), dropped", s.stamp_s,
                  samples_.back().stamp_s);
    return std::string(buf);
  }
  std::optional<std::string> problem;
  if (!samples_.empty()) {
    const double gap = s.stamp_s - samples_.back().stamp_s;
    stats_.largest_gap_s = std::max(stats_.largest_gap_s, gap);
    if (gap > max_gap_s_) {
      ++stats_.gaps;
      gap_ends_.push_back(s.stamp_s);
      std::snprintf(buf, sizeof buf, "IMU gap of %.3f s before %.6f s (> %.3f s): no IMU across it", gap, s.stamp_s,
                    max_gap_s_);
      problem = std::string(buf);
    }
  }
  samples_.push_back(s);
  ++stats_.accepted;
  return problem;
}

bool ImuBuffer::covers(double t0_s, double t1_s) const {
  if (samples_.empty()) return false;
  if (samples_.front().stamp_s > t0_s + tolerance_s_ || samples_.back().stamp_s < t1_s - tolerance_s_) return false;
  if (samples_.front().stamp_s > t0_s && samples_.back().stamp_s < t1_s && samples_.size() < 2) return false;
  // No gap ends inside (t0 - tol, t1 + tol]: the interval would span missing data.
  for (double g : gap_ends_)
    if (g > t0_s - tolerance_s_ && g <= t1_s + tolerance_s_) return false;
  return true;
}

std::size_t ImuBuffer::lowerIndex(double t_s) const {
  auto it = std::upper_bound(samples_.begin(), samples_.end(), t_s,
                             [](double t, const imu::ImuSample& s) { return t < s.stamp_s; });
  return it == samples_.begin() ? 0 : static_cast<std::size_t>(it - samples_.begin() - 1);
}

imu::ImuSample ImuBuffer::interpolate(double t_s) const {
  if (t_s <= samples_.front().stamp_s) {
    imu::ImuSample s = samples_.front();
    s.stamp_s = t_s;
    return s;
  }
  if (t_s >= samples_.back().stamp_s) {
    imu::ImuSample s = samples_.back();
    s.stamp_s = t_s;
    return s;
  }
  const std::size_t i = lowerIndex(t_s);
  const auto& a = samples_[i];
  const auto& b = samples_[i + 1];
  const double u = (t_s - a.stamp_s) / (b.stamp_s - a.stamp_s);
  imu::ImuSample s;
  s.stamp_s = t_s;
  s.gyro_radps = (1 - u) * a.gyro_radps + u * b.gyro_radps;
  s.accel_mps2 = (1 - u) * a.accel_mps2 + u * b.accel_mps2;
  return s;
}

std::vector<Eigen::Matrix3d> ImuBuffer::rotationsAt(double t0_s, const std::vector<double>& times_s,
                                                    const Eigen::Vector3d& gyro_bias) const {
  // Integrate forward from the earliest requested time, then express relative to t0.
  std::vector<double> all(times_s);
  all.push_back(t0_s);
  std::sort(all.begin(), all.end());
  std::vector<Eigen::Matrix3d> R_start(all.size(), Eigen::Matrix3d::Identity());
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  imu::ImuSample prev = interpolate(all.front());
  std::size_t next = lowerIndex(all.front()) + 1;
  for (std::size_t k = 1; k < all.size(); ++k) {
    const double t = all[k];
    while (next < samples_.size() && samples_[next].stamp_s < t) {
      const auto& s = samples_[next];
      R = R * imu::expSO3((0.5 * (prev.gyro_radps + s.gyro_radps) - gyro_bias) * (s.stamp_s - prev.stamp_s));
      prev = s;
      ++next;
    }
    const imu::ImuSample e = interpolate(t);
    R = R * imu::expSO3((0.5 * (prev.gyro_radps + e.gyro_radps) - gyro_bias) * (t - prev.stamp_s));
    prev = e;
    R_start[k] = R;
  }
  const std::size_t i0 = static_cast<std::size_t>(std::lower_bound(all.begin(), all.end(), t0_s) - all.begin());
  const Eigen::Matrix3d R0_inv = R_start[i0].transpose();
  std::vector<Eigen::Matrix3d> out;
  out.reserve(times_s.size());
  for (double t : times_s) {
    const std::size_t i = static_cast<std::size_t>(std::lower_bound(all.begin(), all.end(), t) - all.begin());
    out.push_back(R0_inv * R_start[i]);
  }
  return out;
}

imu::PreintegratedImu ImuBuffer::preintegrate(double t0_s, double t1_s, const imu::ImuNoiseParams& noise,
                                              const imu::ImuBias& bias) const {
  imu::PreintegratedImu pre;
  pre.bias_lin = bias;
  imu::ImuSample prev = interpolate(t0_s);
  for (std::size_t i = lowerIndex(t0_s) + 1; i < samples_.size() && samples_[i].stamp_s < t1_s; ++i) {
    const auto& s = samples_[i];
    if (s.stamp_s <= prev.stamp_s) continue;
    pre = imu::integrateInterval(pre, 0.5 * (prev.gyro_radps + s.gyro_radps), 0.5 * (prev.accel_mps2 + s.accel_mps2),
                                 s.stamp_s - prev.stamp_s, noise);
    prev = s;
  }
  const imu::ImuSample e = interpolate(t1_s);
  if (t1_s > prev.stamp_s)
    pre = imu::integrateInterval(pre, 0.5 * (prev.gyro_radps + e.gyro_radps), 0.5 * (prev.accel_mps2 + e.accel_mps2),
                                 t1_s - prev.stamp_s, noise);
  return pre;
}

std::vector<imu::ImuSample> ImuBuffer::samplesBetween(double t0_s, double t1_s) const {
  std::vector<imu::ImuSample> out;
  for (const auto& s : samples_)
    if (s.stamp_s >= t0_s && s.stamp_s <= t1_s) out.push_back(s);
  return out;
}

void ImuBuffer::dropBefore(double t_s) {
  while (samples_.size() > 2 && samples_[1].stamp_s < t_s) samples_.pop_front();
  while (!gap_ends_.empty() && gap_ends_.front() < t_s - 10.0) gap_ends_.pop_front();
}

}  // namespace slamnav::slam3d
