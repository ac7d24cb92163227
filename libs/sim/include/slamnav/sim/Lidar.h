// Simulated 2D lidar: rays cast through the static grid (MRPT's
// laserScanSimulator) and against the moving obstacles, plus range noise.
#pragma once

#include <cstdint>
#include <memory>
#include <random>
#include <vector>

#include "slamnav/common/Pose2.h"
#include "slamnav/config/Field.h"
#include "slamnav/sim/Shape2.h"

namespace mrpt::obs {
class CObservation2DRangeScan;
}

namespace slamnav::sim {

class WorldMap;

struct LidarParams {
  double fov_deg = 270.0;
  int beams = 271;
  double max_range_m = 15.0;
  double range_noise_std_m = 0.01;
  double mount_x_m = 0.0;     ///< laser ahead of the base origin
  double mount_z_m = 0.3;     ///< laser height (MRPT's navigator filters obstacles by height)
  std::uint32_t seed = 2;

  template <class V>
  void visit(V& v) {
    v.field("fov_deg", fov_deg, "field of view", config::between(1, 360));
    v.field("beams", beams, "number of rays", config::between(2, 10000));
    v.field("max_range_m", max_range_m, "largest measured range", config::positive());
    v.field("range_noise_std_m", range_noise_std_m, "Gaussian range noise std", config::nonNegative());
    v.field("mount_x_m", mount_x_m, "laser position ahead of the base origin");
    v.field("mount_z_m", mount_z_m, "laser height above the floor", config::nonNegative());
    v.field("seed", seed, "random seed of the range noise");
  }
  void validate() const {}
};

class Lidar {
 public:
  explicit Lidar(const LidarParams& params);

  /// One scan from `T_world_base` at `stamp_s` (simulated seconds since the
  /// epoch of mrpt::Clock), seeing the grid and the given obstacles (world frame).
  std::shared_ptr<mrpt::obs::CObservation2DRangeScan> scan(const WorldMap& world, const common::Pose2& T_world_base,
                                                           const std::vector<Shape2>& obstacles, double stamp_s);
  const LidarParams& params() const { return params_; }

 private:
  LidarParams params_;
  std::mt19937 rng_;
};

}  // namespace slamnav::sim
