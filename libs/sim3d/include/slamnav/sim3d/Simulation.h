// Runs a 3D scenario and writes an observations-only rawlog in time order
// (VLP-16 sweeps, IMU, GPS, wheel odometry; UNIX stamps from the scenario's
// start epoch) with ground truth beside it. All outputs are written atomically;
// a stop request (Ctrl-C) ends the run at the next sweep and keeps what was
// simulated so far.
#pragma once

#include <cstddef>
#include <ostream>
#include <string>

#include "slamnav/sim3d/Scenario3D.h"

namespace slamnav::sim3d {

struct SimulationOutputs {
  std::string rawlog;       ///< ".gz" suffix: gzip
  std::string gt_tum;       ///< base pose at every lidar sweep stamp (first firing of the sweep)
  std::string gt_imu_tum;   ///< base pose at every IMU stamp ("" to skip)
  std::string effective_ini;
};

/// OUT.gt.tum, OUT.gt-imu.tum, OUT.effective.ini for a rawlog path OUT.
SimulationOutputs defaultOutputs(const std::string& rawlog, const std::string& gt_tum = "");

struct SimulationReport {
  double simulated_s = 0, wall_s = 0, path_length_m = 0;
  std::size_t sweeps = 0, packets = 0, lidar_returns = 0, imu_samples = 0, gps_fixes = 0, gps_outliers = 0,
              odometry_samples = 0, records = 0;
  bool stopped = false;  ///< ended early by a stop request
};

SimulationReport simulate(const Scenario3D& s, const SimulationOutputs& out, std::ostream* progress);

}  // namespace slamnav::sim3d
