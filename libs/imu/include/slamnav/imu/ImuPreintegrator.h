// Accumulates IMU samples between two keyframes into a PreintegratedImu.
// The increments span from the first to the last accepted sample's stamp, so
// keyframes should be stamped at (or interpolated to) sample stamps. Bad
// samples are returned as problems and leave the state unchanged.
#pragma once

#include <optional>
#include <string>

#include "slamnav/imu/ImuParams.h"
#include "slamnav/imu/ImuTypes.h"
#include "slamnav/imu/PreintegratedImu.h"

namespace slamnav::imu {

enum class SampleProblemKind { NonIncreasingStamp, GapTooLarge, NonFinite };
std::string toString(SampleProblemKind k);

struct SampleProblem {
  SampleProblemKind kind;
  double stamp_s;
  double previous_stamp_s;
  std::string message;  ///< one line, e.g. "IMU sample at 1.2 s: gap 0.3 s > 0.05 s"
};

class ImuPreintegrator {
 public:
  ImuPreintegrator(const ImuNoiseParams& noise, const ImuParams& params, const ImuBias& bias_lin = {});

  /// Integrates the interval since the previous sample; nullopt when accepted.
  std::optional<SampleProblem> add(const ImuSample& sample);
  /// Starts a new keyframe interval at the last sample (kept as its first sample)
  /// with a new linearisation bias.
  void restart(const ImuBias& bias_lin);

  const PreintegratedImu& preintegrated() const { return pre_; }
  std::size_t samples() const { return samples_; }

 private:
  std::optional<SampleProblem> check(const ImuSample& sample) const;

  ImuNoiseParams noise_;
  ImuParams params_;
  PreintegratedImu pre_;
  std::optional<ImuSample> last_;
  std::size_t samples_ = 0;
};

}  // namespace slamnav::imu
