// slamnav simulate: run a 3D scenario (scenarios/3d-*.ini) and write a rawlog
// with VLP-16 packets, IMU, GPS and wheel odometry, the ground truth beside it
// (OUT.gt.tum at sweep stamps, OUT.gt-imu.tum at IMU stamps) and
// OUT.effective.ini.
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "Command.h"
#include "DriverCommands.h"
#include "slamnav/common/AtomicFile.h"
#include "slamnav/common/Error.h"
#include "slamnav/common/StopRequest.h"
#include "slamnav/sim3d/Simulation.h"

namespace slamnav::app {
namespace {

int runSimulate(const Args& raw) {
  const Args args = raw.parse({"scenario", "out", "gt"}, {});
  const std::string scenario = args.required("scenario"), out = args.required("out");
  const sim3d::Scenario3D s = sim3d::loadScenario3D(scenario);
  const auto outputs = sim3d::defaultOutputs(out, args.option("gt").value_or(""));
  for (const auto& f : {outputs.rawlog, outputs.gt_tum}) {
    const auto parent = std::filesystem::path(f).parent_path();
    if (!parent.empty()) common::ensureDirectory(parent.string());
  }
  common::installStopHandler();
  const sim3d::SimulationReport r = sim3d::simulate(s, outputs, &std::cerr);
  std::printf("%s: %.1f s simulated (%.0f m path) in %.1f s wall (%.1fx real time)%s\n", s.name.c_str(), r.simulated_s,
              r.path_length_m, r.wall_s, r.wall_s > 0 ? r.simulated_s / r.wall_s : 0.0,
              r.stopped ? "  STOPPED early, outputs hold what was simulated" : "");
  std::printf("  %zu sweeps (%zu packets, %zu returns), %zu IMU, %zu GPS (%zu outliers), %zu odometry, %zu records\n",
              r.sweeps, r.packets, r.lidar_returns, r.imu_samples, r.gps_fixes, r.gps_outliers, r.odometry_samples,
              r.records);
  std::printf("-> %s\n   %s\n   %s\n   %s\n", outputs.rawlog.c_str(), outputs.gt_tum.c_str(),
              outputs.gt_imu_tum.c_str(), outputs.effective_ini.c_str());
  return r.stopped ? 130 : 0;
}

}  // namespace

SLAMNAV_COMMAND("simulate", kSimulateSummary, kSimulateUsage, runSimulate);

}  // namespace slamnav::app
