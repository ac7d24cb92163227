#include "slamnav/sim3d/Simulation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "Observations.h"
#include "slamnav/common/AtomicFile.h"
#include "slamnav/common/Progress.h"
#include "slamnav/common/StopRequest.h"
#include "slamnav/io/RawlogWriter.h"

namespace slamnav::sim3d {

namespace {

void tumLine(std::ostream& os, double stamp, const Eigen::Isometry3d& T) {
  const Eigen::Quaterniond q(T.linear());
  const Eigen::Vector3d p = T.translation();
  char b[256];
  std::snprintf(b, sizeof b, "%.6f %.6f %.6f %.6f %.9f %.9f %.9f %.9f\n", stamp, p.x(), p.y(), p.z(), q.x(), q.y(),
                q.z(), q.w());
  os << b;
}

// Observations of one lidar period, in stamp order (ties: IMU, odometry, GPS, lidar).
struct Pending {
  double stamp;
  int order;
  mrpt::obs::CObservation::Ptr obs;
};

}  // namespace

SimulationOutputs defaultOutputs(const std::string& rawlog, const std::string& gt_tum) {
  SimulationOutputs o;
  o.rawlog = rawlog;
  o.gt_tum = gt_tum.empty() ? rawlog + ".gt.tum" : gt_tum;
  const std::string base = o.gt_tum.size() > 4 && o.gt_tum.substr(o.gt_tum.size() - 4) == ".tum"
                               ? o.gt_tum.substr(0, o.gt_tum.size() - 4)
                               : o.gt_tum;
  o.gt_imu_tum = base + "-imu.tum";
  o.effective_ini = rawlog + ".effective.ini";
  return o;
}

SimulationReport simulate(const Scenario3D& s, const SimulationOutputs& out, std::ostream* progress) {
  // 1. World, trajectory and sensors, each with its own seed stream.
  const Trajectory traj(s.trajectory);
  const World world = buildWorld(s.world, s.scenario.seed, traj.pathSamples(1.0));
  const double epoch = s.scenario.start_epoch_s;
  const std::uint64_t seed = s.scenario.seed;
  Vlp16Simulator lidar(s.lidar, seed * 4 + 0);
  ImuSimulator imu(s.imu, seed * 4 + 1);
  GpsSimulator gps(s.gps, seed * 4 + 2);
  OdometrySimulator odo(s.odometry, seed * 4 + 3);

  const double duration = s.scenario.max_duration_s > 0 ? std::min(s.scenario.max_duration_s, traj.duration())
                                                         : traj.duration();
  const double period = 1.0 / s.lidar.rate_hz;
  const auto windows = std::size_t(std::floor(duration / period + 1e-9));

  SimulationReport rep;
  rep.path_length_m = traj.length();
  io::RawlogWriter writer(out.rawlog);
  std::ostringstream gt, gt_imu;
  common::Progress bar("simulate " + s.name, windows * period, "records", progress);

  // 2. One lidar period at a time: everything stamped in [n T, (n+1) T), sorted.
  for (std::size_t n = 0; n < windows && !common::stopRequested(); ++n) {
    const double end = (n + 1) * period;
    std::vector<Pending> batch;
    while (s.imu.enabled && imu.stampOf(imu.index()) < end - 1e-9) {
      const ImuReading r = imu.next(traj);
      batch.push_back({r.sample.stamp_s, 0, imuObservation(r, epoch, s.imu)});
      if (!out.gt_imu_tum.empty()) tumLine(gt_imu, epoch + r.sample.stamp_s, traj.pose(r.sample.stamp_s));
      ++rep.imu_samples;
    }
    while (s.odometry.enabled && odo.stampOf(odo.index()) < end - 1e-9) {
      const OdometryReading r = odo.next(traj);
      batch.push_back({r.stamp_s, 1, odometryObservation(r, epoch, s.odometry)});
      ++rep.odometry_samples;
    }
    while (s.gps.enabled && gps.stampOf(gps.index()) < end - 1e-9) {
      const GpsFix f = gps.next(traj, epoch);
      batch.push_back({f.stamp_s, 2, gpsObservation(f, epoch, s.gps)});
      ++rep.gps_fixes;
      rep.gps_outliers += f.outlier;
    }
    if (s.lidar.enabled) {
      const Vlp16Sweep sw = lidar.sweep(n, world, traj, epoch);
      rep.packets += sw.packets.size();
      rep.lidar_returns += sw.returns;
      ++rep.sweeps;
      batch.push_back({sw.stamp_s, 3, velodyneObservation(sw, epoch, s.lidar)});
      tumLine(gt, epoch + sw.stamp_s, traj.pose(sw.stamp_s));
    }
    std::stable_sort(batch.begin(), batch.end(), [](const Pending& a, const Pending& b) {
      return a.stamp != b.stamp ? a.stamp < b.stamp : a.order < b.order;
    });
    for (const auto& p : batch) writer.write(*p.obs);
    rep.records += batch.size();
    rep.simulated_s = end;
    bar.update(end, rep.records);
  }
  rep.stopped = common::stopRequested();
  bar.finish();

  // 3. Outputs (also after a stop: the rawlog holds whole periods only).
  writer.commit();
  common::writeFileAtomically(out.gt_tum, gt.str());
  if (!out.gt_imu_tum.empty() && s.imu.enabled) common::writeFileAtomically(out.gt_imu_tum, gt_imu.str());
  if (!out.effective_ini.empty()) s.effective.save(out.effective_ini);
  rep.wall_s = bar.elapsedSeconds();
  return rep;
}

}  // namespace slamnav::sim3d
