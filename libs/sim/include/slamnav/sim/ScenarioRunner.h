// Runs one scenario with one navigator: steps simulator and navigator at the
// scenario's fixed period on the simulated MRPT clock, measures the run and
// writes run.rawlog, path.png, metrics.json, effective.ini and the
// trajectories ground_truth.txt, odometry.txt, reported_pose.txt (stamp x y yaw).
#pragma once

#include <string>

#include "slamnav/sim/NavigatorUnderTest.h"
#include "slamnav/sim/RunResult.h"
#include "slamnav/sim/Scenario.h"

namespace slamnav::sim {

struct RunOptions {
  std::string output_dir;  ///< "" = write nothing
  bool write_rawlog = true;
  bool write_image = true;
  /// Plug a real localizer in for pose_source = localization (default: noisy ground truth).
  Localizer localizer;
};

RunResult runScenario(const Scenario& scenario, const NavigatorFactory& factory, const RunOptions& options = {});

}  // namespace slamnav::sim
