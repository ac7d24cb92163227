// Whole-log lidar odometry: ours (scan to local map) vs MRPT's ICP-SLAM map
// builder, same scans and odometry, scored at the ground-truth poses.
#include <iostream>
#include <sstream>

#include "../../unit/odometry/CarmenLog.h"
#include "MrptIcpSlam.h"
#include "slamnav/common/ThreadCpuClock.h"
#include "slamnav/odometry/LidarOdometry.h"
#include "slamnav/odometry/ScanPreprocessor.h"

using namespace slamnav;
using namespace slamnav::odometry;

namespace {
struct Scored {
  double ate_m, rpe_t_m, rpe_r_deg, scans_per_s;
};

Scored score(const std::vector<common::Pose2>& est, const std::vector<common::Pose2>& gt, double seconds,
             std::size_t n_scans) {
  const test::Rpe r = test::rpe(est, gt, 1);
  return {test::ateRmse(est, gt), r.translation_m, r.rotation_rad * 180 / M_PI, double(n_scans) / seconds};
}

std::string row(const std::string& log, const std::string& who, const Scored& s, double speedup) {
  std::ostringstream o;
  o.setf(std::ios::fixed);
  o.precision(3);
  o << "| " << log << " | " << who << " | " << s.ate_m << " | " << s.rpe_t_m << " | " << s.rpe_r_deg << " | ";
  o.precision(0);
  if (speedup > 0) o << s.scans_per_s << " | ";
  else o << "- | ";
  o.precision(2);
  if (speedup > 0) o << speedup << "x |\n";
  else o << "- |\n";
  return o.str();
}

std::string runLog(const std::string& label, const std::string& log_path, const std::string& gt_path) {
  const auto scans = test::readFlaser(log_path);
  const auto gt = test::readTum(gt_path);
  const PreprocessParams pre;
  std::vector<common::Pose2> ours, peer, wheel, truth;
  double t_ours = 0, t_peer = 0;
  LidarOdometry odo(OdometryParams{}, MatcherParams{});
  bench::MrptIcpSlam mrpt;
  for (std::size_t i = 0; i < scans.size(); ++i) {
    std::optional<common::Pose2> inc;
    if (i > 0) inc = common::between(scans[i - 1].T_odom_base, scans[i].T_odom_base);
    const double t0 = common::threadCpuSeconds();
    const OdometryResult r = odo.registerFrame(preprocessScan(test::toPolar(scans[i]), pre), scans[i].stamp_s, inc);
    const double t1 = common::threadCpuSeconds();
    const common::Pose2 p = mrpt.process(scans[i].ranges_m, pre.max_range_m, scans[i].stamp_s, inc);
    const double t2 = common::threadCpuSeconds();
    t_ours += t1 - t0;
    t_peer += t2 - t1;
    const auto g = gt.find(scans[i].stamp_s);
    if (g == gt.end()) continue;
    ours.push_back(r.T_odom_base);
    peer.push_back(p);
    wheel.push_back(scans[i].T_odom_base);
    truth.push_back(g->second);
  }
  const Scored so = score(ours, truth, t_ours, scans.size()), sp = score(peer, truth, t_peer, scans.size());
  const Scored sw = score(wheel, truth, 1, scans.size());
  std::ostringstream o;
  o << row(label, "slamnav lidar odometry", so, so.scans_per_s / sp.scans_per_s)
    << row(label, "MRPT CMetricMapBuilderICP (icp-slam LM ini)", sp, 1.0)
    << row(label, "wheel odometry", sw, 0.0);
  std::cerr << label << " done\n";
  return o.str();
}
}  // namespace

std::string odometrySection() {
  const std::string d = SLAMNAV_SHARED_DATASETS;
  std::ostringstream o;
  o << "\n**Lidar odometry over whole logs** (no loop closure; scored at the ground-truth poses: ATE after "
       "planar alignment, RPE between consecutive ground-truth poses; scans/s = CPU time of "
       "registration incl. preprocessing, single thread)\n\n"
    << "| log | system | ATE [m] | RPE [m] | RPE [deg] | scans/s | speed vs MRPT |\n|---|---|---|---|---|---|---|\n";
  o << runLog("ACES (radish, real odometry, 7374 scans)", d + "/radish/aces.clf.gz", d + "/radish/aces.gt.tum");
  o << runLog("Intel (radish, real odometry, 13631 scans)", d + "/radish/intel.clf.gz", d + "/radish/intel.gt.tum");
  for (const char* log : {"aces", "intel", "seattle", "freiburg-101"})
    o << runLog(std::string(log) + " (carmen, simulated odometry)", d + "/carmen/" + log + ".log.gz",
                d + "/carmen/" + log + ".gt.tum");
  return o.str();
}
