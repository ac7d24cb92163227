#include "slamnav/slam/Slam2DOutputs.h"

#include <cstdio>
#include <sstream>

#include "slamnav/backend/GraphFile.h"
#include "slamnav/common/AtomicFile.h"
#include "slamnav/eval/TumFile.h"
#include "slamnav/mapping/MapOutputs.h"

namespace slamnav::slam {
namespace {
eval::Trajectory toTrajectory(const std::vector<StampedPose2>& poses) {
  eval::Trajectory t;
  for (const auto& p : poses)
    if (t.empty() || p.stamp_s > t.poses().back().stamp_s) t.appendPlanar(p.stamp_s, p.pose);
  return t;
}
}  // namespace

std::string formatLoopClosures(const std::vector<LoopRecord>& loops) {
  std::ostringstream o;
  o << "stamp,current_kf,candidate_kf,distance_m,gate_m,accepted,reason,fitness_m,overlap,correction_m,"
       "correction_deg,dx_m,dy_m,dyaw_rad,final_weight,final_chi2\n";
  char buf[512];
  for (const auto& r : loops) {
    const auto& d = r.decision;
    std::snprintf(buf, sizeof buf, "%.6f,%zu,%zu,%.3f,%.3f,%d,%s,%.4f,%.3f,%.3f,%.2f,%.4f,%.4f,%.5f,%.3f,%.3f\n",
                  r.stamp_s, r.current, r.candidate, r.distance_m, r.gate_m, d.accepted ? 1 : 0, d.reason.c_str(),
                  d.fitness_m, d.overlap, d.correction_m, d.correction_deg, d.T_cand_cur.x, d.T_cand_cur.y,
                  d.T_cand_cur.yaw, r.final_weight, r.final_chi2);
    o << buf;
  }
  return o.str();
}

std::string formatScanRecords(const std::vector<ScanRecord>& scans) {
  std::ostringstream o;
  o << "stamp,keyframe,registered,recovered,degenerate_dims,overlap,fitness_m,support_weak,support_strong,"
       "support_rot,weak_axis_x,weak_axis_y,x,y,yaw,wheel_dx,wheel_dy,wheel_dyaw,gated\n";
  char buf[512];
  for (const auto& r : scans) {
    std::snprintf(buf, sizeof buf, "%.6f,%d,%d,%d,%d,%.3f,%.4f,%.0f,%.0f,%.0f,%.3f,%.3f,%.4f,%.4f,%.5f,%.4f,%.4f,%.5f,%d\n",
                  r.stamp_s, r.keyframe, r.registered, r.recovered, r.degenerate_dims, r.overlap, r.fitness_m,
                  r.localizability(0), r.localizability(1), r.localizability(2), r.weak_axis_odom.x(),
                  r.weak_axis_odom.y(), r.T_odom_base.x, r.T_odom_base.y, r.T_odom_base.yaw, r.wheel_increment.x,
                  r.wheel_increment.y, r.wheel_increment.yaw, r.standing ? 2 : (r.gated ? 1 : 0));
    o << buf;
  }
  return o.str();
}

Slam2DOutputFiles writeSlam2DOutputs(const std::string& dir, const Slam2D& slam,
                                     const std::vector<std::shared_ptr<mrpt::obs::CObservation2DRangeScan>>& kf_scans,
                                     const mapping::MappingConfig& mapping) {
  Slam2DOutputFiles out;
  eval::writeTum(dir + "/trajectory.tum", toTrajectory(slam.trajectory()));
  out.written.push_back("trajectory.tum");
  eval::writeTum(dir + "/keyframes.tum", toTrajectory(slam.keyframes()));
  out.written.push_back("keyframes.tum");
  common::writeFileAtomically(dir + "/graph.g2o",
                              [&](std::ostream& o) { backend::writeG2o(o, slam.graph().graph()); });
  out.written.push_back("graph.g2o");
  common::writeFileAtomically(dir + "/loop_closures.csv", formatLoopClosures(slam.loops()));
  out.written.push_back("loop_closures.csv");
  common::writeFileAtomically(dir + "/odometry.csv", formatScanRecords(slam.scanRecords()));
  out.written.push_back("odometry.csv");
  // Maps from the optimised keyframes and their scans.
  std::vector<mapping::PosedScan> posed;
  for (std::size_t k = 0; k < kf_scans.size() && k < slam.graph().size(); ++k)
    posed.push_back({slam.graph().pose(k), kf_scans[k]});
  const mapping::MapProducts maps = mapping::buildMaps(posed, mapping.grid, mapping.points);
  for (const auto& f : mapping::writeMapOutputs(dir, posed, maps, mapping.output)) out.written.push_back(f);
  return out;
}

}  // namespace slamnav::slam
