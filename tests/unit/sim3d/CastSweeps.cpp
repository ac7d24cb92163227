#include "CastSweeps.h"

#include "slamnav/io/Vlp16Decoder.h"
#include "slamnav/sim3d/Scenario3D.h"
#include "slamnav/sim3d/World.h"

namespace slamnav::sim3d::test {

odometry3d::Cloud3 decodeToBase(const Vlp16Sweep& sw, const Eigen::Isometry3d& T_base_lidar, double min_range_m,
                                double max_range_m) {
  std::vector<io::Vlp16Laser> calib;
  for (const LaserCalib& l : vlp16Calibration()) calib.push_back({l.vertical_rad, 0, 0, 0, 0});
  const io::Vlp16Points pts = io::decodeVlp16(sw.packets[0].data(), sw.packets.size(), calib, {min_range_m, max_range_m});
  odometry3d::Cloud3 c;
  c.xyz = pts.xyz;
  c.time_s = pts.time_s;
  c.ring = pts.ring;
  c.stamp_s = sw.stamp_s;
  return odometry3d::transformCloud(c, T_base_lidar);
}

CastSweeps castScenarioSweeps(const std::string& scenario_file, std::size_t first, std::size_t count) {
  const Scenario3D s = loadScenario3D(scenario_file);
  CastSweeps out{Trajectory(s.trajectory), {}, {}};
  const World world = buildWorld(s.world, s.scenario.seed, out.traj.pathSamples(1.0));
  const Vlp16Simulator lidar(s.lidar, s.scenario.seed * 4);
  const Eigen::Isometry3d T_base_lidar = poseFromVector(s.lidar.pose_on_base);
  for (std::size_t n = first; n < first + count; ++n) {
    const Vlp16Sweep sw = lidar.sweep(n, world, out.traj, s.scenario.start_epoch_s);
    out.raw.push_back(decodeToBase(sw, T_base_lidar, s.lidar.min_range_m, s.lidar.max_range_m));
    out.T_world_base.push_back(out.traj.pose(sw.stamp_s));
  }
  return out;
}

}  // namespace slamnav::sim3d::test
