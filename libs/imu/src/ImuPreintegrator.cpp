#include "slamnav/imu/ImuPreintegrator.h"

#include <cmath>
#include <sstream>

namespace slamnav::imu {

std::string toString(SampleProblemKind k) {
  switch (k) {
    case SampleProblemKind::NonIncreasingStamp: return "non-increasing stamp";
    case SampleProblemKind::GapTooLarge: return "gap too large";
    case SampleProblemKind::NonFinite: return "non-finite value";
  }
  return "?";
}

ImuPreintegrator::ImuPreintegrator(const ImuNoiseParams& noise, const ImuParams& params, const ImuBias& bias_lin)
    : noise_(noise), params_(params) {
  pre_.bias_lin = bias_lin;
}

std::optional<SampleProblem> ImuPreintegrator::check(const ImuSample& s) const {
  const double prev = last_ ? last_->stamp_s : s.stamp_s;
  std::ostringstream msg;
  msg.precision(12);
  msg << "IMU sample at " << s.stamp_s << " s: ";
  if (!std::isfinite(s.stamp_s) || !s.gyro_radps.allFinite() || !s.accel_mps2.allFinite()) {
    msg << "non-finite stamp or reading";
    return SampleProblem{SampleProblemKind::NonFinite, s.stamp_s, prev, msg.str()};
  }
  if (!last_) return std::nullopt;
  const double gap = s.stamp_s - prev;
  if (gap <= 0.0) {
    msg << "not after the previous sample at " << prev << " s";
    return SampleProblem{SampleProblemKind::NonIncreasingStamp, s.stamp_s, prev, msg.str()};
  }
  if (gap > params_.max_sample_gap_s) {
    msg << "gap " << gap << " s > max_sample_gap_s " << params_.max_sample_gap_s << " s";
    return SampleProblem{SampleProblemKind::GapTooLarge, s.stamp_s, prev, msg.str()};
  }
  return std::nullopt;
}

std::optional<SampleProblem> ImuPreintegrator::add(const ImuSample& sample) {
  if (auto problem = check(sample)) return problem;
  if (last_) {
    const Eigen::Vector3d w = 0.5 * (last_->gyro_radps + sample.gyro_radps);
    const Eigen::Vector3d a = 0.5 * (last_->accel_mps2 + sample.accel_mps2);
    pre_ = integrateInterval(pre_, w, a, sample.stamp_s - last_->stamp_s, noise_);
  }
  last_ = sample;
  ++samples_;
  return std::nullopt;
}

void ImuPreintegrator::restart(const ImuBias& bias_lin) {
  pre_ = PreintegratedImu{};
  pre_.bias_lin = bias_lin;
  samples_ = last_ ? 1 : 0;
}

}  // namespace slamnav::imu
