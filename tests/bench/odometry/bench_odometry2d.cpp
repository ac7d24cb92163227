// Benchmark: our 2D scan matchers against MRPT's CICP on the same real scan
// pairs with the same initial guesses (accuracy vs ground truth, time per
// match), and our lidar odometry over whole logs. Writes its section of
// docs/benchmarks.md.
//
//   build/bin/bench_odometry2d [--docs PATH | --no-docs]
#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <iostream>
#include <sstream>

#include "../../unit/odometry/CarmenLog.h"
#include "MrptIcp.h"
#include "slamnav/common/MarkedSection.h"
#include "slamnav/common/ThreadCpuClock.h"
#include "slamnav/odometry/LidarOdometry.h"
#include "slamnav/odometry/ScanPreprocessor.h"

using namespace slamnav;
using namespace slamnav::odometry;

namespace {
const std::string kShared = SLAMNAV_SHARED_DATASETS;

struct Pair {
  Points2 source, target;
  common::Pose2 guess, truth;  // T_target_source
};

struct Stats {
  std::string name;
  std::vector<double> et, er;
  int declared_ok = 0;
  double seconds = 0;
};

double pct(std::vector<double> v, double q) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, std::size_t(q * double(v.size())))];
}

std::vector<Pair> acesRelationPairs() {
  const auto scans = test::readFlaser(kShared + "/radish/aces.clf.gz");
  std::map<double, std::size_t> by_stamp;
  for (std::size_t i = 0; i < scans.size(); ++i) by_stamp[scans[i].stamp_s] = i;
  std::ifstream rel(kShared + "/radish/aces.relations");
  const PreprocessParams pre;
  std::vector<Pair> out;
  double t1, t2, x, y, z, r, p, yaw;
  while (rel >> t1 >> t2 >> x >> y >> z >> r >> p >> yaw) {
    const auto a = by_stamp.find(t1), b = by_stamp.find(t2);
    if (a == by_stamp.end() || b == by_stamp.end()) continue;
    const auto& sa = scans[a->second];
    const auto& sb = scans[b->second];
    out.push_back({preprocessScan(test::toPolar(sb), pre), preprocessScan(test::toPolar(sa), pre),
                   common::between(sa.T_odom_base, sb.T_odom_base), common::Pose2(x, y, yaw)});
  }
  return out;
}

std::vector<Pair> intelConsecutivePairs() {
  const auto scans = test::readFlaser(kShared + "/carmen/intel.log.gz");
  const auto gt = test::readTum(kShared + "/carmen/intel.gt.tum");
  const PreprocessParams pre;
  std::vector<Pair> out;
  for (std::size_t i = 0; i + 1 < scans.size(); ++i) {
    const auto ga = gt.find(scans[i].stamp_s), gb = gt.find(scans[i + 1].stamp_s);
    if (ga == gt.end() || gb == gt.end()) continue;
    out.push_back({preprocessScan(test::toPolar(scans[i + 1]), pre), preprocessScan(test::toPolar(scans[i]), pre),
                   common::between(scans[i].T_odom_base, scans[i + 1].T_odom_base),
                   common::between(ga->second, gb->second)});
  }
  return out;
}

using MatchFn = std::function<std::pair<common::Pose2, bool>(const Pair&)>;

Stats run(const std::string& name, const std::vector<Pair>& pairs, const MatchFn& fn) {
  Stats s{name, {}, {}, 0, 0};
  const double t0 = common::threadCpuSeconds();
  std::vector<std::pair<common::Pose2, bool>> res;
  res.reserve(pairs.size());
  for (const auto& p : pairs) res.push_back(fn(p));
  s.seconds = common::threadCpuSeconds() - t0;
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const common::Pose2 e = common::between(pairs[i].truth, res[i].first);
    s.et.push_back(std::hypot(e.x, e.y));
    s.er.push_back(std::abs(e.yaw) * 180 / M_PI);
    s.declared_ok += res[i].second;
  }
  return s;
}

MatchFn ours(const std::string& method) {
  MatcherParams mp;
  mp.method = method;
  mp.ndt_cell_m = 0.5;
  std::shared_ptr<ScanMatcher> m = makeScanMatcher(mp);
  return [m](const Pair& p) {
    const MatchTarget target(p.target);  // k-d tree and normals: part of the cost
    const MatchResult r = m->match(p.source, target, p.guess);
    return std::make_pair(r.T_target_source, r.success());
  };
}

MatchFn peer(const std::string& algo) {
  return [algo](const Pair& p) {
    const bench::PeerResult r = bench::mrptIcp(p.source, p.target, p.guess, algo);
    return std::make_pair(r.T_target_source, true);
  };
}

std::string table(const std::string& title, const std::vector<Pair>& pairs, const std::vector<Stats>& all) {
  const Stats& ref = all.back();  // MRPT CICP (LM) is last
  std::ostringstream o;
  o.setf(std::ios::fixed);
  o.precision(2);
  o << "\n**" << title << "** (" << pairs.size() << " pairs)\n\n"
    << "| matcher | declared ok | e_t median [cm] | e_t p90 [cm] | e_yaw median [deg] | e_yaw p90 [deg] "
       "| within 5 cm & 1 deg | CPU/match [ms] | speed vs CICP-LM | median e_t vs CICP-LM |\n"
    << "|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& s : all) {
    int good = 0;
    for (std::size_t i = 0; i < s.et.size(); ++i) good += s.et[i] < 0.05 && s.er[i] < 1.0;
    const double ms = 1e3 * s.seconds / double(pairs.size());
    o << "| " << s.name << " | " << 100.0 * s.declared_ok / double(pairs.size()) << " % | " << 100 * pct(s.et, 0.5)
      << " | " << 100 * pct(s.et, 0.9) << " | " << pct(s.er, 0.5) << " | " << pct(s.er, 0.9) << " | "
      << 100.0 * good / double(pairs.size()) << " % | " << ms << " | " << ref.seconds / s.seconds << "x | "
      << pct(s.et, 0.5) / pct(ref.et, 0.5) << " |\n";
  }
  return o.str();
}

std::string matcherSection(const std::string& title, const std::vector<Pair>& pairs) {
  std::vector<Stats> all;
  for (const char* m : {"icp_point_to_point", "icp_point_to_line", "ndt", "hybrid"}) {
    all.push_back(run(m, pairs, ours(m)));
    std::cerr << title << ": " << m << " done\n";
  }
  all.push_back(run("MRPT CICP classic", pairs, peer("classic")));
  all.push_back(run("MRPT CICP LM", pairs, peer("lm")));
  return table(title, pairs, all);
}
}  // namespace

std::string odometrySection();  // bench_odometry_sequence.cpp

int main(int argc, char** argv) {
  std::string docs = std::string(SLAMNAV_SOURCE_DIR) + "/docs/benchmarks.md";
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--no-docs")) docs.clear();
    else if (!std::strcmp(argv[i], "--docs") && i + 1 < argc) docs = argv[++i];
    else { std::cerr << "usage: bench_odometry2d [--docs PATH | --no-docs]\n"; return 2; }
  }
  std::ostringstream md;
  md << "## 2D scan matching and lidar odometry (libs/odometry)\n\n"
     << "Reproduce: `cmake --build build --target bench_odometry2d && build/bin/bench_odometry2d` "
        "(Release, one run; times are CPU time of the benchmark thread, since this 2-core box is shared).\n\n"
     << "Same preprocessed points (range 0.1-30 m, 5 cm voxels) and the same initial guess (the log's odometry) "
        "for every matcher. Our time includes building the target (k-d tree, normals); MRPT's includes its "
        "point maps. MRPT CICP runs the [ICP] section of `icp-slam_demo_LM.ini` with decimation 1. "
        "Errors against ground truth; CICP never declares failure.\n";
  md << matcherSection("ACES, hand-verified relations (radish aces.clf + aces.relations)", acesRelationPairs());
  md << matcherSection("Intel, consecutive scans ~1 m apart, simulated noisy odometry (carmen intel)",
                       intelConsecutivePairs());
  md << odometrySection();
  std::cout << md.str();
  if (!docs.empty()) {
    common::replaceMarkedSection(docs, "odometry2d", md.str());
    std::cerr << "wrote section odometry2d of " << docs << "\n";
  }
  return 0;
}
