// Inputs of the 3D benchmark: sweeps in the base frame with per-point times and,
// when known, the ground-truth base pose at each sweep's stamp.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "slamnav/odometry3d/Cloud3.h"

namespace slamnav::bench {

struct Sequence3D {
  std::string name;
  std::string source;  ///< where it came from (file, or how it was generated)
  std::vector<odometry3d::Cloud3> sweeps;  ///< base frame, time_s per point
  std::vector<Eigen::Isometry3d> T_world_base;  ///< ground truth per sweep (empty: none)
  bool hasTruth() const { return !T_world_base.empty(); }
};

/// A ray-cast VLP-16 (10 Hz, 1800 firings x 16 rings, 1 cm noise) driven `laps`
/// times round an ellipse in a 30 x 20 m walled yard with boxes at `speed_mps`,
/// with the motion distortion of a real spinning sensor.
Sequence3D rayCastYard(int laps, double speed_mps);

/// CObservationVelodyneScan sweeps of an MRPT rawlog (sensor pose applied);
/// truth from a TUM file (stamp x y z qx qy qz qw, nearest stamp) when given.
Sequence3D velodyneRawlog(const std::string& name, const std::string& path, const std::string& tum_truth = "",
                          std::size_t max_sweeps = 100000);

}  // namespace slamnav::bench
