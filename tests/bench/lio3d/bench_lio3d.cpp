// Benchmark of the 3D lidar-inertial pipeline on the simulated sequences:
// `slamnav map --config ini/lio-3d.ini` with [lio3d] switched between lidar
// only, + IMU, + IMU + wheel odometry, + loop closure, + GPS (and the
// shipped configuration registering each sweep at its start), and the
// peer, frame-to-frame PCL NDT / ICP odometry, on the same rawlogs in one run:
// KITTI relative translational error (100..800 m segments), SE(3)-aligned
// ATE, per-sweep time (mean, p95) and rate, ratios to the peer, memory over
// the run (local map and RSS at the first / middle / last sample). Writes the
// `lio3d-table` section of docs/benchmarks.md (inside `lio3d`, whose reading is written by hand).
//
//   bench_lio3d [--data DIR] [--sequences parking,corridor,campus,aggressive] [--peers ndt,icp]
//               [--configs 0,1,2,3,4,5 (lidar only, + IMU, + IMU + wheel, + IMU + wheel + loops,
//                                      + IMU + wheel + GPS + loops, the same as 3 registered at the sweep start)]
//               [--jobs N (runs N sequences / configurations at once, each a child process; rows keep the
//                      table order; CPU times are per thread, so they stay valid)] [--no-write]
#include <algorithm>
#include <atomic>
#include <mutex>
#include <thread>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "PclBaseline.h"
#include "slamnav/common/MarkedSection.h"
#include "slamnav/eval/AbsoluteTrajectoryError.h"
#include "slamnav/eval/KittiRelativeError.h"
#include "slamnav/eval/TumFile.h"

namespace fs = std::filesystem;
using namespace slamnav;

namespace {
std::string read(const std::string& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
double number(const std::string& json, const std::string& key) {
  std::smatch m;
  if (std::regex_search(json, m, std::regex("\"" + key + "\": (-?[0-9.eE+-]+)"))) return std::stod(m[1]);
  return NAN;
}
bool flag(const std::string& json, const std::string& key) {
  return json.find("\"" + key + "\": true") != std::string::npos;
}
int shell(const std::string& cmd) {
  const int rc = std::system((cmd + " > /dev/null 2>&1").c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}
int run(const std::string& args) { return shell(std::string(SLAMNAV_EXE) + " " + args); }
/// ini/lio-3d.ini with [lio3d] use_imu / use_gnss / loop_closure / use_wheel_odometry / register_at set.
std::string variant(bool imu, bool gnss, bool loop, bool wheel, bool at_start) {
  std::istringstream in(read(std::string(SLAMNAV_SOURCE_DIR) + "/ini/lio-3d.ini"));
  std::ostringstream out;
  std::string line, section;
  auto b = [](bool v) { return v ? "true" : "false"; };
  while (std::getline(in, line)) {
    if (!line.empty() && line[0] == '[') section = line;
    if (section == "[lio3d]" && line.rfind("use_imu =", 0) == 0) line = std::string("use_imu = ") + b(imu);
    if (section == "[lio3d]" && line.rfind("use_gnss =", 0) == 0) line = std::string("use_gnss = ") + b(gnss);
    if (section == "[lio3d]" && line.rfind("loop_closure =", 0) == 0) line = std::string("loop_closure = ") + b(loop);
    if (section == "[lio3d]" && line.rfind("use_wheel_odometry =", 0) == 0)
      line = std::string("use_wheel_odometry = ") + b(wheel);
    if (section == "[lio3d]" && line.rfind("register_at =", 0) == 0)
      line = std::string("register_at = ") + (at_start ? "start" : "mid");
    out << line << "\n";
  }
  return out.str();
}
struct Config {
  const char* name;
  bool imu, gnss, loop, wheel = false, at_start = false;
};
struct Row {
  std::string seq, config;
  double sweeps = NAN, kitti = NAN, ate = NAN, ate_max = NAN, loops = NAN, gps = NAN, ms = NAN, p95 = NAN;
  double degenerate = NAN, wheel_factors = NAN, reg_ms = NAN, loop_ms = NAN;
  std::size_t segments = 0;
  double map_first = NAN, map_mid = NAN, map_last = NAN, rss_first = NAN, rss_mid = NAN, rss_last = NAN;
  double kf_first = NAN, kf_mid = NAN, kf_last = NAN, kf_mib = NAN, kf_mib_memory = NAN;
  bool peer = false;
  std::string note;
};
std::string fmt(const char* f, double v) {
  if (!std::isfinite(v)) return "–";
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}
void score(Row& r, const eval::Trajectory& est, const eval::Trajectory& gt) {
  if (est.size() < 2) return;
  eval::AteParams ap;
  ap.alignment = eval::Alignment::Se3;
  const eval::AteResult ate = eval::computeAte(est, gt, ap);
  const eval::KittiResult k = eval::computeKittiError(est, gt);
  r.ate = ate.translation_m.rmse;
  r.ate_max = ate.translation_m.max;
  r.kitti = k.segments ? k.translation_pct : NAN;
  r.segments = k.segments;
}
/// Memory flat: the local map and RSS grow by less than 20 % (and 30 MiB) from the middle to the last sample.
std::string flat(const Row& r) {
  if (!std::isfinite(r.map_last)) return "–";
  const bool map_ok = r.map_last <= 1.2 * r.map_mid + 1000;
  const bool rss_ok = r.rss_last <= 1.2 * r.rss_mid || r.rss_last - r.rss_mid < 30;
  return map_ok && rss_ok ? "yes" : (map_ok ? "map yes, RSS no" : "no");
}
}  // namespace

int main(int argc, char** argv) {
  std::string data = "/tmp/lio3d-bench";
  std::vector<std::string> sequences = {"parking", "corridor", "campus", "aggressive"};
  std::vector<std::string> peers = {"ndt", "icp"};
  bool write = true;
  std::vector<std::string> only_configs;  ///< indices into configs (empty: all)
  int jobs = 1;
  auto split = [](const std::string& s) {
    std::vector<std::string> v;
    std::stringstream ss(s);
    for (std::string x; std::getline(ss, x, ',');)
      if (!x.empty()) v.push_back(x);
    return v;
  };
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--data" && i + 1 < argc) data = argv[++i];
    else if (a == "--sequences" && i + 1 < argc) sequences = split(argv[++i]);
    else if (a == "--peers" && i + 1 < argc) peers = split(argv[++i]);
    else if (a == "--configs" && i + 1 < argc) only_configs = split(argv[++i]);
    else if (a == "--no-write") write = false;
    else if (a == "--jobs" && i + 1 < argc) jobs = std::max(1, std::atoi(argv[++i]));
    else if (a == "--run-peer" && i + 3 < argc) {  // internal: one peer run as a child process
      const std::string log = argv[i + 1], method = argv[i + 2], out = argv[i + 3];
      try {
        const bench::PclBaselineResult b = bench::runPclBaseline(log, method);
        eval::writeTum(out + ".tum", b.trajectory);
        std::ofstream(out + ".txt") << b.sweeps << " " << b.failed << " " << b.seconds_mean << " " << b.seconds_p95 << "\n";
      } catch (const std::exception& e) {
        std::ofstream(out + ".err") << e.what() << "\n";
        return 1;
      }
      return 0;
    } else {
      std::cerr << "usage: bench_lio3d [--data DIR] [--sequences parking,corridor,campus,aggressive] [--peers ndt,icp] "
                   "[--configs 0,1,2,3,4,5] [--jobs N] [--no-write]\n";
      return 2;
    }
  }
  fs::create_directories(data);
  const std::vector<Config> configs = {{"lidar only", false, false, false},
                                       {"+ IMU", true, false, false},
                                       {"+ IMU + wheel", true, false, false, true},
                                       {"+ IMU + wheel + loops", true, false, true, true},
                                       {"+ IMU + wheel + GPS + loops", true, true, true, true},
                                       {"+ IMU + wheel + loops, sweep start", true, false, true, true, true}};
  // Every (sequence, configuration) and (sequence, peer) is one job run as a child process; rows keep
  // the table order whatever order the jobs finish in.
  struct Job {
    std::string seq, log;
    int config = -1;  ///< index into configs, or -1: the peer
    std::string peer;
  };
  std::vector<Job> job_list;
  std::map<std::string, eval::Trajectory> gts;
  for (const auto& seq : sequences) {
    const std::string log = data + "/3d-" + seq + ".rawlog";
    if (!fs::exists(log)) {
      std::cout << "simulating " << seq << " ...\n";
      if (run("simulate --scenario " + std::string(SLAMNAV_SOURCE_DIR) + "/scenarios/3d-" + seq + ".ini --out " + log)) {
        std::cerr << "cannot simulate " << seq << "\n";
        return 1;
      }
    }
    gts[seq] = eval::readTum(log + ".gt.tum");
    const bool has_gps = std::regex_search(read(log + ".effective.ini"), std::regex("\\[gps\\][^\\[]*\nenabled = true"));
    for (std::size_t ci = 0; ci < configs.size(); ++ci) {
      if (configs[ci].gnss && !has_gps) continue;
      if (!only_configs.empty() &&
          std::find(only_configs.begin(), only_configs.end(), std::to_string(ci)) == only_configs.end())
        continue;
      job_list.push_back({seq, log, int(ci), ""});
    }
    for (const auto& peer : peers) job_list.push_back({seq, log, -1, peer});
  }
  std::vector<Row> rows(job_list.size());
  const std::string self = fs::read_symlink("/proc/self/exe").string();
  std::mutex print_mutex;
  auto runJob = [&](std::size_t ji) {
    const Job& jb = job_list[ji];
    const eval::Trajectory& gt = gts[jb.seq];
    Row& r = rows[ji];
    r.seq = jb.seq;
    if (jb.config >= 0) {
      const Config& c = configs[std::size_t(jb.config)];
      const std::string out = data + "/out-" + jb.seq + "-" + std::to_string(c.imu) + std::to_string(c.gnss) +
                              std::to_string(c.loop) + std::to_string(c.wheel) + std::to_string(c.at_start);
      fs::create_directories(out);
      const std::string ini = out + ".ini";
      std::ofstream(ini) << variant(c.imu, c.gnss, c.loop, c.wheel, c.at_start);
      fs::remove(out + "/report.json");  // a failed run must not score the last run's outputs
      fs::remove(out + "/trajectory.tum");
      const int rc = run("map --config " + ini + " --input " + jb.log + " --out " + out);
      const std::string rep = read(out + "/report.json");
      r.config = c.name;
      score(r, eval::readTum(out + "/trajectory.tum"), gt);
      r.sweeps = number(rep, "sweeps");
      r.loops = number(rep, "loops_accepted");
      r.gps = number(rep, "gnss_factors");
      r.degenerate = number(rep, "degenerate_sweeps");
      r.wheel_factors = number(rep, "wheel_factors");
      r.ms = 1000.0 * number(rep, "sweep_cpu_seconds_mean");
      r.p95 = 1000.0 * number(rep, "sweep_cpu_seconds_p95");
      r.reg_ms = number(rep, "registration");
      r.loop_ms = number(rep, "loop_search") + number(rep, "loop_submap") + number(rep, "loop_align") +
                  number(rep, "loop_solve");
      r.map_first = number(rep, "local_map_points_first");
      r.map_mid = number(rep, "local_map_points_mid");
      r.map_last = number(rep, "local_map_points_last");
      r.rss_first = number(rep, "rss_mib_first");
      r.rss_mid = number(rep, "rss_mib_mid");
      r.rss_last = number(rep, "rss_mib_last");
      r.kf_first = number(rep, "keyframes_first");
      r.kf_mid = number(rep, "keyframes_mid");
      r.kf_last = number(rep, "keyframes_last");
      r.kf_mib = number(rep, "keyframe_cloud_mib");
      r.kf_mib_memory = number(rep, "keyframe_cloud_mib_in_memory");
      if (rc != 0 || !flag(rep, "complete")) r.note = "rc " + std::to_string(rc) + (flag(rep, "complete") ? "" : ", incomplete");
    } else {
      r.config = "PCL " + std::string(jb.peer == "ndt" ? "NDT" : "ICP") + " f2f (peer)";
      r.peer = true;
      const std::string out = data + "/peer-" + jb.seq + "-" + jb.peer;
      fs::remove(out + ".txt");
      const int rc = shell(self + " --run-peer " + jb.log + " " + jb.peer + " " + out);
      std::ifstream res(out + ".txt");
      std::size_t sweeps = 0, failed = 0;
      double mean = NAN, p95 = NAN;
      if (rc == 0 && (res >> sweeps >> failed >> mean >> p95)) {
        score(r, eval::readTum(out + ".tum"), gt);
        r.sweeps = double(sweeps);
        r.ms = 1000.0 * mean;
        r.p95 = 1000.0 * p95;
        if (failed) r.note = std::to_string(failed) + " not converged";
      } else {
        std::string e = read(out + ".err");
        while (!e.empty() && e.back() == '\n') e.pop_back();
        r.note = e.empty() ? "rc " + std::to_string(rc) : e;
      }
    }
    std::lock_guard<std::mutex> lock(print_mutex);
    std::cout << r.seq << " / " << r.config << ": KITTI " << fmt("%.2f", r.kitti) << " %, ATE " << fmt("%.3f", r.ate)
              << " m, " << fmt("%.1f", r.ms) << " ms/sweep" << (r.note.empty() ? "" : " (" + r.note + ")") << std::endl;
  };
  {
    std::atomic<std::size_t> next{0};
    std::vector<std::thread> workers;
    for (int w = 0; w < std::min<int>(jobs, int(job_list.size())); ++w)
      workers.emplace_back([&] {
        for (std::size_t ji; (ji = next++) < job_list.size();) runJob(ji);
      });
    for (auto& t : workers) t.join();
  }
  std::ostringstream table;
  table << "| sequence | configuration | sweeps | KITTI t-err % (segments) | ATE RMSE m (SE3) | ATE max m | t-err / best "
           "peer | loops | GPS factors | degenerate sweeps | wheel factors | ms / sweep (CPU) mean | p95 | of which "
           "registration / loops | Hz | Hz / best peer | local map pts first / mid / last | RSS MiB first / mid / last "
           "| keyframes first / mid / last | keyframe clouds MiB total / in memory | flat? |\n"
           "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const Row& r : rows) {
    double best_kitti = NAN, best_hz = NAN, best_ate = NAN;  // the peer with the lowest t-err (or ATE) on this sequence
    for (const Row& p : rows)
      if (p.peer && p.seq == r.seq) {
        const bool better = std::isfinite(p.kitti) ? !(p.kitti >= best_kitti) : (!std::isfinite(best_kitti) && !(p.ate >= best_ate));
        if (better && (std::isfinite(p.kitti) || std::isfinite(p.ate))) {
          best_kitti = p.kitti;
          best_ate = p.ate;
          best_hz = 1000.0 / p.ms;
        }
      }
    const double hz = 1000.0 / r.ms;
    auto three = [](double a, double b, double c) { return fmt("%.0f", a) + " / " + fmt("%.0f", b) + " / " + fmt("%.0f", c); };
    table << "| " << r.seq << " | " << r.config << (r.note.empty() ? "" : " (" + r.note + ")") << " | "
          << fmt("%.0f", r.sweeps) << " | " << fmt("%.2f", r.kitti) << " (" << r.segments << ") | " << fmt("%.4f", r.ate)
          << " | " << fmt("%.3f", r.ate_max) << " | "
          << (r.peer ? "–" : std::isfinite(best_kitti) ? fmt("%.3g×", r.kitti / best_kitti) : "ATE " + fmt("%.3g×", r.ate / best_ate))
          << " | " << (r.peer ? "–" : fmt("%.0f", r.loops)) << " | " << (r.peer ? "–" : fmt("%.0f", r.gps)) << " | "
          << (r.peer ? "–" : fmt("%.0f", r.degenerate) + " / " + fmt("%.0f", r.sweeps)) << " | "
          << (r.peer ? "–" : fmt("%.0f", r.wheel_factors)) << " | " << fmt("%.1f", r.ms) << " | " << fmt("%.1f", r.p95)
          << " | " << (r.peer ? "–" : fmt("%.1f", r.reg_ms) + " / " + fmt("%.1f", r.loop_ms)) << " | " << fmt("%.1f", hz)
          << " | " << (r.peer ? "–" : fmt("%.3g×", hz / best_hz)) << " | "
          << (r.peer ? "–" : three(r.map_first, r.map_mid, r.map_last)) << " | "
          << (r.peer ? "–" : three(r.rss_first, r.rss_mid, r.rss_last)) << " | "
          << (r.peer ? "–" : three(r.kf_first, r.kf_mid, r.kf_last)) << " | "
          << (r.peer ? "–" : fmt("%.1f", r.kf_mib) + " / " + fmt("%.1f", r.kf_mib_memory)) << " | "
          << (r.peer ? "–" : flat(r)) << " |\n";
  }
  std::ostringstream section;
  section << "`slamnav map --config ini/lio-3d.ini` on the `slamnav simulate` sequences (VLP-16 packets 10 Hz with "
             "per-point time and motion during the sweep, IMU 200 Hz with bias random walk, wheel odometry 50 Hz with "
             "1 % scale error, GPS 5 Hz with outliers on campus), [lio3d] use_imu / use_wheel_odometry / use_gnss / "
             "loop_closure / register_at switched per row (the shipped ini/lio-3d.ini = + IMU + wheel + GPS + loops, "
             "registered at the sweep's middle), everything else as shipped; beside it the peer: frame-to-frame PCL "
             "1.13 NDT (resolution 1 m) / ICP (1 m pairing) odometry on the same decoded, base-frame, preprocessed "
             "sweeps (no IMU, no deskew). KITTI t-err: the devkit's relative translational error over 100..800 m "
             "ground-truth segments (– : the corridor is 80 m; its ratio is then by ATE). ATE: SE(3)-aligned. "
             "Degenerate sweeps: the front end's localizability flag; wheel factors: planar wheel odometry factors on "
             "keyframe edges whose registration was degenerate. ms / sweep: thread CPU time of the whole per-sweep "
             "step (deskew, preprocess, registration, graph update, loop search + verification; the Velodyne decode "
             "before it is not included), of which registration (odometry3d update incl. local-map insertion) and "
             "loops (search, submap, match, solve; report.json `stage_cpu_ms_per_sweep` has every stage); the peer = "
             "preprocess + registration. Ratios: ours / the peer with the lowest t-err on that sequence (t-err: "
             "lower is better; Hz: higher is better). Memory: sampled every 50 sweeps (first / middle / last); "
             "keyframe clouds = what the pipeline keeps for loops and maps (xyz floats), total and the part in "
             "memory (the rest is in the spill file, [lio3d] keyframe_clouds_in_memory); flat = local map and RSS "
             "grow < 20 % (or < 30 MiB) from the middle to the last sample. Each row is its own process ("
             << jobs << " at a time in this run).\n\n"
          << table.str() << "\nReproduce:\n\n```bash\n"
          << "cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DSLAMNAV_BUILD_BENCHMARKS=ON && cmake --build build -j2 "
             "--target bench_lio3d\nbuild/bin/bench_lio3d --data " << data << " --sequences ";
  for (std::size_t i = 0; i < sequences.size(); ++i) section << (i ? "," : "") << sequences[i];
  section << " --peers ";
  for (std::size_t i = 0; i < peers.size(); ++i) section << (i ? "," : "") << peers[i];
  if (!only_configs.empty()) {
    section << " --configs ";
    for (std::size_t i = 0; i < only_configs.size(); ++i) section << (i ? "," : "") << only_configs[i];
  }
  section << " --jobs " << jobs << "\n```\n";
  if (write)
    common::replaceMarkedSection(std::string(SLAMNAV_SOURCE_DIR) + "/docs/benchmarks.md", "lio3d-table", section.str());
  std::cout << section.str();
  return 0;
}
