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
#include "slamnav/odometry3d/Deskew.h"
#include "slamnav/odometry3d/LidarOdometry3D.h"
#include "slamnav/odometry3d/Preprocess3D.h"

using namespace slamnav;
using namespace slamnav::odometry3d;
using bench::Sequence3D;

namespace {
double threadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}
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

Run runOne(const std::string& name, const Sequence3D& seq, Step step) {
  Run r;
  r.name = name;
  const double rss0 = rssMiB();
  for (const Cloud3& c : seq.sweeps) {
    const double t0 = threadCpuSeconds();
    const Outcome o = step(c);
    r.ms.push_back(1000 * (threadCpuSeconds() - t0));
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

Step scanToMap(const std::string& method, const Preprocess3DParams& pre, bool deskew_sweeps = true) {
  LidarOdometry3DParams p;
  p.matcher.method = method;
  auto odo = std::make_shared<LidarOdometry3D>(p);
  auto mm = std::make_shared<MotionModel>();
  return [=](const Cloud3& raw) {
    // 1. Deskew with the last motion, 2. preprocess, 3. register to the map.
    const Cloud3 c = preprocess(raw.hasTime() && deskew_sweeps ? deskew(raw, mm->sweepMotion()) : raw, pre);
    const Registration3DResult r = odo->update(c, odo->predictConstantVelocity(c.stamp_s), Matrix6d::Zero());
    mm->advance(r.T_target_source, c.stamp_s);
    return Outcome{r.T_target_source, r.converged, odo->localMapSize(), r.termination};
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
    Outcome o{mm->pose, true, 0, {}};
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
    Outcome o{pcl->update(c.xyz), true, 0, {}};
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

std::string fmt(double v, int prec) {
  if (std::isnan(v)) return "–";
  std::ostringstream o;
  o << std::fixed << std::setprecision(prec) << v;
  return o.str();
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
  for (const char* ours : {"ours scan-to-map hybrid", "ours scan-to-map icp", "ours f2f icp", "ours f2f ndt"})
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
}  // namespace

int main(int argc, char** argv) {
  int laps = 2;
  std::size_t max_sweeps = 100000;
  std::string docs = std::string(SLAMNAV_SOURCE_DIR) + "/docs/benchmarks.md";
  std::vector<std::string> rawlogs;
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
    else { std::cerr << "unknown argument " << a << "\n"; return 2; }
  }
  try {
    std::vector<Sequence3D> seqs;
    seqs.push_back(bench::rayCastYard(laps, 6.0));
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
       << "every method gets the same preprocessed sweeps and a constant-velocity guess. PCL 1.13 (Debian):\n"
       << "`NormalDistributionsTransform` (resolution 1 m), `IterativeClosestPoint` and `GeneralizedIterativeClosestPoint`\n"
       << "(max correspondence 1 m), frame-to-frame. RTE: translation error over 10 m segments (KITTI style).\n\n";
    for (auto& s : seqs) {
      if (s.sweeps.size() > max_sweeps) s.sweeps.resize(max_sweeps);
      if (s.sweeps.size() < 2) throw std::runtime_error(s.name + ": fewer than two sweeps");
      if (s.hasTruth() && s.T_world_base.size() > s.sweeps.size()) s.T_world_base.resize(s.sweeps.size());
      std::cerr << s.name << ": " << s.sweeps.size() << " sweeps\n";
      std::vector<Run> runs;
      runs.push_back(runOne("ours scan-to-map hybrid", s, scanToMap("hybrid", pre)));
      runs.push_back(runOne("ours scan-to-map icp", s, scanToMap("icp", pre)));
      runs.push_back(runOne("ours scan-to-map ndt", s, scanToMap("ndt", pre)));
      runs.push_back(runOne("ours scan-to-map icp, no deskew", s, scanToMap("icp", pre, false)));
      runs.push_back(runOne("ours f2f icp", s, frameToFrame("icp", pre)));
      runs.push_back(runOne("ours f2f ndt", s, frameToFrame("ndt", pre)));
      runs.push_back(runOne("PCL NDT f2f", s, pclFrameToFrame("ndt", pre)));
      runs.push_back(runOne("PCL ICP f2f", s, pclFrameToFrame("icp", pre)));
      runs.push_back(runOne("PCL GICP f2f", s, pclFrameToFrame("gicp", pre)));
      for (auto& r : runs) score(r, s, &runs.front());
      const std::string t = table(s, runs);
      std::cout << t << std::flush;
      md << t;
    }
    md << "Peak RSS of the whole benchmark process: " << fmt(common::peakRssMiB(), 0) << " MiB.\n";
    if (!docs.empty()) common::replaceMarkedSection(docs, "odometry3d", md.str());
  } catch (const std::exception& e) {
    std::cerr << "bench_odometry3d: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
