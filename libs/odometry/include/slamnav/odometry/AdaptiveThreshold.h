// KISS-ICP's adaptive pairing distance (Vizzo et al., RA-L 2023, sec. III-C):
// the spread of the motion-prediction error bounds how far a correct pair can be.
#pragma once

#include "slamnav/common/Pose2.h"

namespace slamnav::odometry {

class AdaptiveThreshold {
 public:
  /// `range_m`: lever arm turning a yaw error into a point displacement.
  AdaptiveThreshold(double initial_m, double min_m, double max_m, double range_m, double min_motion_m)
      : initial_m_(initial_m), min_m_(min_m), max_m_(max_m), range_m_(range_m), min_motion_m_(min_motion_m) {}

  /// Point displacement caused by the pose error `deviation` (eq. 6 of the paper).
  double modelError(const common::Pose2& deviation) const;
  /// Record the deviation between predicted and registered pose, when the robot moved.
  void update(const common::Pose2& deviation, double motion_m);
  /// sigma of the prediction error; pairs are searched within 3 sigma.
  double sigma() const;
  double pairingDistance() const;

 private:
  double initial_m_, min_m_, max_m_, range_m_, min_motion_m_;
  double sse_ = 0.0;
  long samples_ = 0;
};

}  // namespace slamnav::odometry
