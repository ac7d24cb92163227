// Benchmark: our 3D lidar odometry (scan-to-local-map, deskewed) and our
// frame-to-frame NDT / point-to-plane ICP against PCL's NDT, ICP and GICP used
// frame-to-frame, one run, same sweeps, same preprocessing: per-sweep CPU time
// (mean / p95, Hz), drift (relative translation error %, ATE) against ground
// truth where the input has it, local-map size over the run and RSS growth.
//
//   build/bin/bench_odometry3d [--laps N] [--rawlog NAME=PATH[:TRUTH.tum]]... [--max-sweeps N]
//                              [--docs PATH | --no-docs]
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>

#include "PclOdometry.h"
#include "Sequence3D.h"
#include "slamnav/common/MarkedSection.h"
#include "slamnav/common/PeakMemory.h"
#include "slamnav/common/ThreadCpuClock.h"
#include "slamnav/odometry3d/Deskew.h"
#include "slamnav/odometry3d/LidarOdometry3D.h"
#include "slamnav/odometry3d/Preprocess3D.h"
#include "slamnav/io/CloudPoints.h"
#include "slamnav/io/Vlp16Decoder.h"

#include <mrpt/obs/CObservationVelodyneScan.h>
#include <mrpt/obs/CRawlog.h>
#include <set>
#include <Eigen/Eigenvalues>

using namespace slamnav;
using namespace slamnav::odometry3d;
using bench::Sequence3D;

namespace {
double rssMiB() {
  std::ifstream in("/proc/self/status");
  std::string k;
  while (in >> k)
    if (k == "VmRSS:") {
      double kb = 0;
      in >> kb;
      return kb / 1024.0;
    }
  return 0;
}
double pct(std::vector<double> v, double q) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, std::size_t(q * double(v.size())))];
}

struct Outcome {
  Eigen::Isometry3d T_odom_base;
  bool ok = true;
  std::size_t map_size = 0;
  std::string why;  ///< termination when not ok
  std::string detail;  ///< --trace
};
/// A contender: raw sweep (base frame, per-point times) in, pose out.
using Step = std::function<Outcome(const Cloud3&)>;

struct Run {
  std::string name;
  std::vector<Eigen::Isometry3d> poses;
  std::vector<double> ms;
  std::vector<std::size_t> map_size;
  int failures = 0;
  std::map<std::string, int> why;
  double rss_growth_mib = 0;
  double ate_m = NAN, rte_pct = NAN, vs_ref_cm = NAN;
};

std::string fmt(double v, int prec) {
  if (std::isnan(v)) return "–";
  std::ostringstream o;
  o << std::fixed << std::setprecision(prec) << v;
  return o.str();
}
bool g_trace = false;  ///< --trace: one line per sweep (error of the increment vs ground truth)

Run runOne(const std::string& name, const Sequence3D& seq, Step step) {
  Run r;
  r.name = name;
  const double rss0 = rssMiB();
  for (const Cloud3& c : seq.sweeps) {
    const double t0 = common::threadCpuSeconds();
    const Outcome o = step(c);
    r.ms.push_back(1000 * (common::threadCpuSeconds() - t0));
    const std::size_t k = r.poses.size();
    if (g_trace && k > 0 && seq.hasTruth()) {
      const Eigen::Isometry3d dg = seq.T_world_base[k - 1].inverse() * seq.T_world_base[k];
      const Eigen::Isometry3d de = r.poses[k - 1].inverse() * o.T_odom_base;
      const Eigen::Isometry3d E = dg.inverse() * de;
      std::cerr << "trace " << k << " " << fmt(r.ms.back(), 1) << " ms, gt " << fmt(100 * dg.translation().norm(), 0) << " cm "
                << fmt(Eigen::AngleAxisd(dg.rotation()).angle() * 180 / M_PI, 2) << " deg, err "
                << fmt(100 * E.translation().norm(), 1) << " cm (" << fmt(100 * E.translation().x(), 1) << " " << fmt(100 * E.translation().y(), 1) << " " << fmt(100 * E.translation().z(), 1) << ") " << fmt(Eigen::AngleAxisd(E.rotation()).angle() * 180 / M_PI, 3)
                << " deg, est " << fmt(100 * de.translation().norm(), 1) << " cm "
                << fmt(Eigen::AngleAxisd(de.rotation()).angle() * 180 / M_PI, 2) << " deg rv gt " << (Eigen::AngleAxisd(dg.rotation()).angle() * 180 / M_PI * Eigen::AngleAxisd(dg.rotation()).axis()).transpose().format(Eigen::IOFormat(2)) << " est " << (Eigen::AngleAxisd(de.rotation()).angle() * 180 / M_PI * Eigen::AngleAxisd(de.rotation()).axis()).transpose().format(Eigen::IOFormat(2)) << " " << (o.ok ? "ok" : "FAIL") << " " << o.why << " " << o.detail << "\n";
    }
    r.poses.push_back(o.T_odom_base);
    r.map_size.push_back(o.map_size);
    r.failures += o.ok ? 0 : 1;
    if (!o.ok) ++r.why[o.why];
  }
  r.rss_growth_mib = rssMiB() - rss0;
  return r;
}

// ---- contenders ------------------------------------------------------------
struct MotionModel {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity(), delta = Eigen::Isometry3d::Identity();
  double last_stamp = NAN, dt = 0.1;
  void advance(const Eigen::Isometry3d& T, double stamp) {
    delta = pose.inverse() * T;
    if (!std::isnan(last_stamp) && stamp > last_stamp) dt = stamp - last_stamp;
    pose = T;
    last_stamp = stamp;
  }
  SweepMotion sweepMotion() const {
    const Eigen::Matrix<double, 6, 1> xi = logSe3(delta) / dt;
    return SweepMotion::constantVelocity(xi.head<3>(), xi.tail<3>());
  }
};

enum class Deskew { None, ToStart, ToMiddle };
enum class Guess { Off, Always, AfterTroubleP2p };

Step scanToMap(const std::string& method, const Preprocess3DParams& pre, Deskew mode = Deskew::ToMiddle,
               bool voxel_planes = true, Guess guess = Guess::Off) {
  LidarOdometry3DParams p;
  p.matcher.method = method;
  if (guess != Guess::Off) {  // the wide-basin start (libs/odometry3d GuessSearch3D.h; off by default)
    p.guess_search.yaw_window_deg = 9;
    p.guess_search.yaw_step_deg = 1.5;
    p.guess_search.translation_window_m = 0.5;
    p.guess_search.translation_step_m = 0.25;
    p.guess_search.max_points = 150;
  }
  if (guess == Guess::AfterTroubleP2p) {
    // [odometry3d] guess_search_when = after_trouble, [matcher3d] point_to_point_weight = 1: pairs
    // without a target normal (cones, poles, clutter) at full weight.
    p.guess_search_when = "after_trouble";
    p.matcher.point_to_point_weight = 1.0;
  }
  if (!voxel_planes) {  // the old k-NN normals: [local_map3d] normal_neighbours = 10, normal_max_planarity = 0.15
    p.local_map.target.normal_neighbours = 10;
    p.local_map.target.normal_max_planarity = 0.15;
  }
  auto odo = std::make_shared<LidarOdometry3D>(p);
  auto mm = std::make_shared<MotionModel>();
  return [=](const Cloud3& raw) {
    // 1. Deskew with the last motion (to the sweep's middle: README "Deskew
    // convention"), 2. preprocess, 3. register to the map at that time.
    const bool ds = raw.hasTime() && mode != Deskew::None;
    const SweepMotion motion = mm->sweepMotion();
    const double t_ref = ds && mode == Deskew::ToMiddle ? sweepMidTime(raw) : 0.0;
    const Cloud3 c = preprocess(ds ? deskew(raw, motion, t_ref) : raw, pre);
    const Eigen::Isometry3d guess = odo->predictConstantVelocity(c.stamp_s);
    const Registration3DResult r = odo->update(c, guess, Matrix6d::Zero());
    mm->advance(r.T_target_source, c.stamp_s);
    // The pose at the sweep's stamp (what the ground truth gives): T(stamp) = T(t_ref) T_ref_base(t_ref)^-1.
    const Eigen::Isometry3d T_stamp = t_ref != 0.0 ? r.T_target_source * motion.at(t_ref).inverse() : r.T_target_source;
    Outcome o{T_stamp, r.converged, odo->localMapSize(), r.termination + (r.degenerate ? " degenerate " + std::to_string(r.degenerate_dims) : ""), {}};
    if (g_trace) {
      std::ostringstream d;
      const Eigen::Isometry3d corr = guess.inverse() * r.T_target_source;
      const auto& gs = odo->lastGuessSearch();
      if (gs.moved) d << "search " << gs.guess_score << "->" << gs.score << " ";
      d << "corr " << fmt(100 * corr.translation().norm(), 1) << " cm " << fmt(Eigen::AngleAxisd(corr.rotation()).angle() * 180 / M_PI, 2)
        << " deg it " << r.iterations << " overlap " << fmt(r.overlap, 2) << " fit " << fmt(100 * r.fitness_m, 1) << " cm, pts "
        << c.size() << " map " << odo->localMapSize() << " thr " << fmt(odo->pairingDistance(), 2);
      // Median ground height 6..12 m ahead / behind in the base frame: shows the base's pitch.
      { std::vector<float> zf, zb; for (Eigen::Index i = 0; i < c.xyz.cols(); ++i) { const auto q = c.xyz.col(i); if (std::abs(q.y()) < 3 && q.z() < 1.0) { if (q.x() > 6 && q.x() < 12) zf.push_back(q.z()); if (q.x() < -6 && q.x() > -12) zb.push_back(q.z()); } }
        auto med = [](std::vector<float> v) { if (v.empty()) return double(NAN); std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end()); return double(v[v.size() / 2]); };
        d << " zfront " << fmt(med(zf), 3) << " zback " << fmt(med(zb), 3); }
      d << " support " << r.localizability.transpose().format(Eigen::IOFormat(0));
      if (r.degenerate) d << " basis0 " << r.degenerate_basis.col(0).transpose().format(Eigen::IOFormat(2));
      o.detail = d.str();
    }
    return o;
  };
}

Step frameToFrame(const std::string& method, const Preprocess3DParams& pre) {
  Matcher3DParams p;
  p.method = method;
  std::shared_ptr<Registration3D> reg = makeRegistration3D(p);
  auto prev = std::make_shared<std::unique_ptr<Target3D>>();
  auto mm = std::make_shared<MotionModel>();
  return [=](const Cloud3& raw) {
    const Cloud3 c = preprocess(raw, pre);
    Outcome o{mm->pose, true, 0, {}, {}};
    if (*prev) {
      const Registration3DResult r = reg->align(c, **prev, mm->delta);
      o.ok = r.converged;
      o.why = r.termination;
      o.T_odom_base = mm->pose * (r.converged ? r.T_target_source : mm->delta);
    }
    *prev = std::make_unique<Target3D>(c.xyz, Target3DParams{});
    mm->advance(o.T_odom_base, c.stamp_s);
    return o;
  };
}

Step pclFrameToFrame(const std::string& method, const Preprocess3DParams& pre) {
  auto pcl = std::make_shared<bench::PclOdometry>(method);
  return [=](const Cloud3& raw) {
    const Cloud3 c = preprocess(raw, pre);
    Outcome o{pcl->update(c.xyz), true, 0, {}, {}};
    o.ok = pcl->lastConverged();
    return o;
  };
}

// ---- metrics ---------------------------------------------------------------
void score(Run& r, const Sequence3D& s, const Run* ref) {
  const std::size_t n = r.poses.size();
  if (s.hasTruth()) {
    const Eigen::Isometry3d G0 = s.T_world_base.front();
    double se = 0;
    for (std::size_t k = 0; k < n; ++k)
      se += ((G0.inverse() * s.T_world_base[k]).translation() - r.poses[k].translation()).squaredNorm();
    r.ate_m = std::sqrt(se / double(n));
    // KITTI-style: translation error over every 10 m of travel, in % of it.
    std::vector<double> dist(n, 0.0);
    for (std::size_t k = 1; k < n; ++k)
      dist[k] = dist[k - 1] + (s.T_world_base[k].translation() - s.T_world_base[k - 1].translation()).norm();
    const double L = std::min(10.0, 0.5 * dist.back());
    double sum = 0;
    int cnt = 0;
    for (std::size_t i = 0; i < n; i += 5) {
      std::size_t j = i;
      while (j < n && dist[j] - dist[i] < L) ++j;
      if (j >= n) break;
      const Eigen::Isometry3d dg = s.T_world_base[i].inverse() * s.T_world_base[j];
      const Eigen::Isometry3d de = r.poses[i].inverse() * r.poses[j];
      sum += (dg.inverse() * de).translation().norm() / (dist[j] - dist[i]);
      ++cnt;
    }
    r.rte_pct = cnt ? 100 * sum / cnt : NAN;
  }
  if (ref && ref != &r) {
    double sum = 0;
    for (std::size_t k = 1; k < n; ++k) {
      const Eigen::Isometry3d a = r.poses[k - 1].inverse() * r.poses[k];
      const Eigen::Isometry3d b = ref->poses[k - 1].inverse() * ref->poses[k];
      sum += (a.inverse() * b).translation().norm();
    }
    r.vs_ref_cm = n > 1 ? 100 * sum / double(n - 1) : NAN;
  }
}

double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? NAN : s / double(v.size());
}

std::string whyOf(const Run& r) {
  std::string out;
  for (const auto& [k, n] : r.why) out += (out.empty() ? " (" : ", ") + k + " " + std::to_string(n);
  return out.empty() ? out : out + ")";
}

std::string table(const Sequence3D& s, std::vector<Run>& runs) {
  std::ostringstream o;
  o << "**" << s.name << "** (" << s.sweeps.size() << " sweeps, " << s.source << "; "
    << (s.hasTruth() ? "ground truth" : "no ground truth: increments compared with ours scan-to-map") << ")\n\n";
  o << "| method | mean ms | p95 ms | Hz | failed | RTE % | ATE m | Δ/sweep vs ours-s2m cm | map pts 25% / 50% / 100% | RSS +MiB |\n"
    << "|---|---|---|---|---|---|---|---|---|---|\n";
  for (const Run& r : runs) {
    const double m = mean(r.ms);
    const std::size_t n = r.map_size.size();
    std::string map = "–";
    if (n && r.map_size.back() > 0)
      map = std::to_string(r.map_size[n / 4]) + " / " + std::to_string(r.map_size[n / 2]) + " / " +
            std::to_string(r.map_size.back());
    o << "| " << r.name << " | " << fmt(m, 1) << " | " << fmt(pct(r.ms, 0.95), 1) << " | " << fmt(1000 / m, 1) << " | "
      << r.failures << whyOf(r) << " | " << fmt(r.rte_pct, 2) << " | " << fmt(r.ate_m, 3) << " | " << fmt(r.vs_ref_cm, 1) << " | "
      << map << " | " << fmt(r.rss_growth_mib, 1) << " |\n";
  }
  // Ratios to the PCL peers.
  auto find = [&](const std::string& n) -> const Run* {
    for (const Run& r : runs)
      if (r.name == n) return &r;
    return nullptr;
  };
  o << "\n";
  for (const char* ours : {"ours scan-to-map icp", "ours scan-to-map icp + guess search after trouble, p2p weight 1",
                           "ours scan-to-map ndt", "ours f2f icp", "ours f2f ndt"})
    for (const char* peer : {"PCL NDT f2f", "PCL GICP f2f"}) {
      const Run *a = find(ours), *b = find(peer);
      if (!a || !b) continue;
      o << "- " << ours << " vs " << peer << ": " << fmt(mean(b->ms) / mean(a->ms), 2) << "× the speed";
      if (s.hasTruth()) o << ", " << fmt(b->rte_pct / a->rte_pct, 2) << "× lower drift (RTE)";
      o << "\n";
    }
  o << "\n";
  return o.str();
}
// ---- the real VLP-16 sweep (MRPT's test_velodyne_VLP16.rawlog: one sweep) ------
std::string realSweepTable(const std::string& path) {
  std::ostringstream o;
  // 1. Decoding: ours (io::timedCloudInSensorFrame) vs MRPT 2.5.8 generatePointCloud, same packets.
  mrpt::obs::CRawlog log;
  if (!log.loadFromRawLogFile(path)) throw std::runtime_error(path + ": cannot read");
  std::shared_ptr<mrpt::obs::CObservationVelodyneScan> obs;
  for (std::size_t i = 0; i < log.size() && !obs; ++i)
    obs = std::dynamic_pointer_cast<mrpt::obs::CObservationVelodyneScan>(log.getAsObservation(i));
  if (!obs) throw std::runtime_error(path + ": no CObservationVelodyneScan");
  io::Measurement m;
  m.obs = obs;
  m.kind = io::SensorKind::Cloud3D;
  m.stamp_s = mrpt::Clock::toDouble(obs->timestamp);
  constexpr int kReps = 50;
  double t0 = common::threadCpuSeconds();
  io::TimedCloud ours;
  for (int k = 0; k < kReps; ++k) ours = io::timedCloudInSensorFrame(m);
  const double ours_ms = 1000 * (common::threadCpuSeconds() - t0) / kReps;
  std::size_t mrpt_points = 0;
  t0 = common::threadCpuSeconds();
  for (int k = 0; k < kReps; ++k) {
    mrpt::obs::CObservationVelodyneScan v = *obs;
    mrpt::obs::CObservationVelodyneScan::TGeneratePointCloudParameters gp;
    gp.generatePerPointTimestamp = true;
    v.generatePointCloud(gp);
    mrpt_points = v.point_cloud.size();
  }
  const double mrpt_ms = 1000 * (common::threadCpuSeconds() - t0) / kReps;
  std::set<float> times(ours.time_s.begin(), ours.time_s.end());
  o << "**real VLP-16 sweep** (" << path << ", " << obs->scan_packets.size() << " packets; the log holds one sweep)\n\n"
    << "| decoder | points | distinct point times | ms / sweep |\n|---|---|---|---|\n"
    << "| ours (libs/io Vlp16Decoder) | " << ours.xyz.cols() << " | " << times.size() << " | " << fmt(ours_ms, 2) << " |\n"
    << "| MRPT 2.5.8 generatePointCloud | " << mrpt_points << " | " << obs->scan_packets.size() << " (per packet) | "
    << fmt(mrpt_ms, 2) << " |\n\n";
  // 2. Registration on real geometry: the second-firing half moved by a known transform onto the first.
  Cloud3 sweep;
  sweep.xyz = ours.xyz;
  sweep.ring = ours.ring;
  sweep.time_s = ours.time_s;
  Preprocess3DParams pre;
  pre.min_range_m = 0.5;
  pre.voxel = "fixed";
  pre.voxel_m = 0.2;
  Eigen::Isometry3d T_true = Eigen::Isometry3d::Identity();
  T_true.linear() = (Eigen::AngleAxisd(2.0 * M_PI / 180, Eigen::Vector3d::UnitZ()) *
                     Eigen::AngleAxisd(0.5 * M_PI / 180, Eigen::Vector3d::UnitX())).toRotationMatrix();
  T_true.translation() = Eigen::Vector3d(0.15, -0.1, 0.03);
  const Cloud3 a = preprocess(selectPoints(sweep, io::vlp16FiringHalf(sweep.ring, 0)), pre);
  const Cloud3 b = preprocess(transformCloud(selectPoints(sweep, io::vlp16FiringHalf(sweep.ring, 1)), T_true.inverse()), pre);
  o << "Registration of the second-firing half (moved by 0.18 m, 2.1 deg) onto the first-firing half, both "
       "0.2 m voxels (" << a.size() << " / " << b.size() << " points):\n\n"
    << "| method | error cm | error deg | ms |\n|---|---|---|---|\n";
  auto row = [&](const std::string& name, const std::function<Eigen::Isometry3d()>& f) {
    const double c0 = common::threadCpuSeconds();
    const Eigen::Isometry3d T = f();
    const double ms = 1000 * (common::threadCpuSeconds() - c0);
    const Eigen::Isometry3d E = T_true.inverse() * T;
    o << "| " << name << " | " << fmt(100 * E.translation().norm(), 2) << " | "
      << fmt(Eigen::AngleAxisd(E.rotation()).angle() * 180 / M_PI, 3) << " | " << fmt(ms, 1) << " |\n";
  };
  for (const char* method : {"icp", "ndt"}) {
    row(std::string("ours ") + method, [&] {
      Matcher3DParams p;
      p.method = method;
      p.ndt_max_iterations = 50;
      Target3DParams tp;
      tp.voxel_m = 0.5;
      const Target3D target(a.xyz, tp);
      return makeRegistration3D(p)->align(b, target, Eigen::Isometry3d::Identity()).T_target_source;
    });
  }
  for (const char* method : {"ndt", "icp", "gicp"}) {
    row(std::string("PCL ") + (std::string(method) == "gicp" ? "GICP" : std::string(method) == "ndt" ? "NDT" : "ICP"), [&] {
      bench::PclOdometry pcl(method);
      pcl.update(a.xyz);
      return pcl.update(b.xyz);
    });
  }
  o << "\n";
  return o.str();
}
}  // namespace

int main(int argc, char** argv) {
  int laps = 2;
  std::size_t max_sweeps = 100000;
  std::string docs = std::string(SLAMNAV_SOURCE_DIR) + "/docs/benchmarks.md";
  std::vector<std::string> rawlogs;
  std::string only;
  bool no_raycast = false;
  std::ostringstream cmd;
  cmd << "build/bin/bench_odometry3d";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a != "--docs") cmd << " " << a;
    if (a == "--laps" && i + 1 < argc) { laps = std::atoi(argv[++i]); cmd << " " << argv[i]; }
    else if (a == "--max-sweeps" && i + 1 < argc) { max_sweeps = std::size_t(std::atol(argv[++i])); cmd << " " << argv[i]; }
    else if (a == "--rawlog" && i + 1 < argc) { rawlogs.push_back(argv[++i]); cmd << " " << argv[i]; }
    else if (a == "--docs" && i + 1 < argc) docs = argv[++i];
    else if (a == "--no-docs") docs.clear();
    else if (a == "--only" && i + 1 < argc) { only = argv[++i]; docs.clear(); }  // profiling: one method, no docs
    else if (a == "--no-raycast") no_raycast = true;
    else if (a == "--trace") g_trace = true;
    else { std::cerr << "unknown argument " << a << "\n"; return 2; }
  }
  try {
    std::vector<Sequence3D> seqs;
    if (!no_raycast) seqs.push_back(bench::rayCastYard(laps, 6.0));
    for (const std::string& spec : rawlogs) {
      const auto eq = spec.find('=');
      const std::string name = spec.substr(0, eq), rest = spec.substr(eq + 1);
      const auto colon = rest.find(':');
      seqs.push_back(bench::velodyneRawlog(name, rest.substr(0, colon),
                                           colon == std::string::npos ? "" : rest.substr(colon + 1), max_sweeps));
    }
    Preprocess3DParams pre;
    std::ostringstream md;
    md << "### 3D lidar odometry vs PCL (odometry3d)\n\n"
       << "`" << cmd.str() << "` — per-sweep **CPU** time of one thread (the machine is shared), including\n"
       << "preprocessing (range + density-adaptive voxel, seed rule), deskew and the local-map update for ours;\n"
       << "every method gets the same preprocessed sweeps and a constant-velocity guess. Sweeps come through\n"
       << "libs/io (our VLP-16 decoder: both firings, per-channel time). Ours deskews with the last constant twist\n"
       << "and registers at the sweep's middle (\"deskew to start\": the old reference; README \"Deskew convention\").\n"
       << "Ours scan-to-map uses the defaults: voxel-plane normals ([local_map3d] normal_neighbours = 0,\n"
       << "normal_max_planarity = 0.05) and localizability degeneracy ([matcher3d] degeneracy_min_support = 10);\n"
       << "\"k-NN normals\": the old values (10 neighbours, 0.15), which ini/lio-3d.ini listed until 070887a.\n"
       << "\"+ guess search\": [odometry3d] guess_yaw_window_deg = 9 (step 1.5), guess_translation_window_m = 0.5 (step 0.25),\n"
       << "guess_max_points = 150 before every registration; \"after trouble, p2p weight 1\": the same search only after a\n"
       << "degenerate / failed / max_iterations sweep (guess_search_when = after_trouble) and [matcher3d] point_to_point_weight = 1.\n"
       << "PCL 1.13 (Debian):\n"
       << "`NormalDistributionsTransform` (resolution 1 m), `IterativeClosestPoint` and `GeneralizedIterativeClosestPoint`\n"
       << "(max correspondence 1 m), frame-to-frame. RTE: translation error over 10 m segments (KITTI style).\n\n";
    for (auto& s : seqs) {
      if (s.sweeps.size() > max_sweeps) s.sweeps.resize(max_sweeps);
      if (s.sweeps.size() < 2) throw std::runtime_error(s.name + ": fewer than two sweeps");
      if (s.hasTruth() && s.T_world_base.size() > s.sweeps.size()) s.T_world_base.resize(s.sweeps.size());
      std::cerr << s.name << ": " << s.sweeps.size() << " sweeps\n";
      std::vector<Run> runs;
      auto add = [&](const std::string& name, Step step) {
        if (only.empty() || name == only) runs.push_back(runOne(name, s, std::move(step)));
      };
      add("ours scan-to-map icp", scanToMap("icp", pre));
      add("ours scan-to-map icp + guess search", scanToMap("icp", pre, Deskew::ToMiddle, true, Guess::Always));
      add("ours scan-to-map icp + guess search after trouble, p2p weight 1",
          scanToMap("icp", pre, Deskew::ToMiddle, true, Guess::AfterTroubleP2p));
      add("ours scan-to-map ndt", scanToMap("ndt", pre));
      add("ours scan-to-map icp, k-NN normals", scanToMap("icp", pre, Deskew::ToMiddle, false));
      add("ours scan-to-map icp, deskew to start", scanToMap("icp", pre, Deskew::ToStart));
      add("ours scan-to-map icp, no deskew", scanToMap("icp", pre, Deskew::None));
      add("ours f2f icp", frameToFrame("icp", pre));
      add("ours f2f ndt", frameToFrame("ndt", pre));
      add("PCL NDT f2f", pclFrameToFrame("ndt", pre));
      add("PCL ICP f2f", pclFrameToFrame("icp", pre));
      add("PCL GICP f2f", pclFrameToFrame("gicp", pre));
      for (auto& r : runs) score(r, s, &runs.front());
      const std::string t = table(s, runs);
      std::cout << t << std::flush;
      md << t;
    }
    if (only.empty()) {
      const std::string real = realSweepTable(std::string(SLAMNAV_MRPT_DATASETS) + "/test_velodyne_VLP16.rawlog");
      std::cout << real << std::flush;
      md << real;
    }
    md << "Peak RSS of the whole benchmark process: " << fmt(common::peakRssMiB(), 0) << " MiB.\n";
    if (!docs.empty()) common::replaceMarkedSection(docs, "odometry3d", md.str());
  } catch (const std::exception& e) {
    std::cerr << "bench_odometry3d: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
