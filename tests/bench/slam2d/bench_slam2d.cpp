// 2D SLAM benchmark, one run, same logs: slamnav map vs MRPT icp-slam (its _LM
// config, on our rawlog conversion of the log) vs the log's own odometry.
// Reports ATE, the Kümmerle relations error (ACES), scans/s, peak RSS and the
// ratios to icp-slam, and writes the table into docs/benchmarks.md.
//
// The two timed methods run alternately, each at least --repeats times (default
// 3) and more, up to --max-repeats (10), until it has spent --min-cpu-s (5 s)
// of CPU on the log; the rate is the best run's (least CPU) for both, the
// spread column gives the slowest and fastest rate. Every repeat must write the same trajectory byte for byte
// (deterministic output): if not, the bench says which and exits 2.
//
//   build/bin/bench_slam2d [--only NAME] [--work DIR] [--repeats N] [--max-repeats N] [--min-cpu-s S]
#include <mrpt/io/CFileGZInputStream.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CRawlog.h>
#include <mrpt/serialization/CArchive.h>

#include <algorithm>
#include <utility>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>

#include "ChildProcess.h"
#include "slamnav/common/MarkedSection.h"
#include "slamnav/eval/AbsoluteTrajectoryError.h"
#include "slamnav/eval/Relations.h"
#include "slamnav/eval/TumFile.h"
#include "slamnav/io/MeasurementStream.h"

namespace fs = std::filesystem;
using namespace slamnav;

namespace {
const std::string kShared = SLAMNAV_SHARED_DATASETS;
const std::string kSource = SLAMNAV_SOURCE_DIR;

struct Dataset {
  std::string name, log, gt, relations;
};

std::vector<Dataset> datasets() {
  const std::string r = kShared + "/radish/", c = kShared + "/carmen/";
  std::vector<Dataset> d = {{"radish/aces", r + "aces.clf.gz", r + "aces.gt.tum", r + "aces.relations"},
                            {"radish/intel", r + "intel.clf.gz", r + "intel.gt.tum", ""}};
  for (const char* n : {"aces", "intel", "seattle", "freiburg-101"})
    d.push_back({std::string("carmen/") + n, c + n + ".log.gz", c + n + ".gt.tum", ""});
  d.push_back({"mrpt/sena", std::string(SLAMNAV_MRPT_DATASETS) + "/2006-01ENE-21-SENA_Telecom Faculty_one_loop_only.rawlog",
               "", ""});
  return d;
}

struct Row {
  std::string method;
  std::size_t scans = 0;
  ChildResult run;                     ///< the best repeat (least CPU)
  double cpu_min_s = 0, cpu_max_s = 0;  ///< over the repeats
  int repeats = 0;
  std::string nondeterministic;  ///< which repeat's trajectory differed from the first, if any
  std::optional<double> ate_m, rel_t_mean, rel_t_std, rel_r_mean, rel_r_std;
};

// The log's odometry at every scan (what a robot without SLAM would believe).
eval::Trajectory odometryTrajectory(const std::string& log) {
  io::MeasurementStream s(log, io::IngestParams{});
  eval::Trajectory t;
  std::optional<common::Pose2> last;
  while (auto m = s.next()) {
    if (m->kind == io::SensorKind::WheelOdometry && m->odometry) last = m->odometry;
    if (m->kind != io::SensorKind::Scan2D) continue;
    const auto pose = m->odometry ? m->odometry : last;
    if (pose && (t.empty() || m->stamp_s > t.poses().back().stamp_s)) t.appendPlanar(m->stamp_s, *pose);
  }
  return t;
}

// icp-slam writes one "step x y yaw" line per observation of the rawlog, in
// file order; the scans' lines get the scans' stamps.
eval::Trajectory icpSlamTrajectory(const std::string& rawlog, const std::string& path_file) {
  std::vector<std::optional<double>> scan_stamp;
  mrpt::io::CFileGZInputStream f(rawlog);
  auto arch = mrpt::serialization::archiveFrom(f);
  mrpt::obs::CActionCollection::Ptr acts;
  mrpt::obs::CSensoryFrame::Ptr sf;
  mrpt::obs::CObservation::Ptr obs;
  size_t entry = 0;
  while (mrpt::obs::CRawlog::getActionObservationPairOrObservation(arch, acts, sf, obs, entry)) {
    const bool is_scan = obs && IS_CLASS(*obs, mrpt::obs::CObservation2DRangeScan);
    scan_stamp.push_back(is_scan ? std::optional<double>(mrpt::Clock::toDouble(obs->timestamp)) : std::nullopt);
  }
  eval::Trajectory t;
  std::ifstream in(path_file);
  std::size_t step;
  double x, y, yaw;
  while (in >> step >> x >> y >> yaw)
    if (step < scan_stamp.size() && scan_stamp[step] && (t.empty() || *scan_stamp[step] > t.poses().back().stamp_s))
      t.appendPlanar(*scan_stamp[step], common::Pose2(x, y, yaw));
  return t;
}

void score(Row& row, const eval::Trajectory& est, const Dataset& d) {
  row.scans = est.size();
  if (d.gt.empty() || est.empty()) return;
  const auto ate = eval::computeAte(est, eval::readTum(d.gt), {});
  if (ate.ok()) row.ate_m = ate.translation_m.rmse;
  if (d.relations.empty()) return;
  const auto rel = eval::computeRelationsError(est, eval::readRelations(d.relations), {});
  row.rel_t_mean = rel.translation_m.mean, row.rel_t_std = rel.translation_m.std;
  row.rel_r_mean = rel.rotation_deg.mean, row.rel_r_std = rel.rotation_deg.std;
}

std::string icpSlamIni(const std::string& rawlog) {
  std::ifstream in("/usr/share/mrpt/config_files/icp-slam/icp-slam_demo_LM.ini");
  std::ostringstream out;
  std::string line;
  while (std::getline(in, line)) {
    auto starts = [&](const char* k) { return line.rfind(k, 0) == 0; };
    if (starts("rawlog_file")) line = "rawlog_file=" + rawlog;
    else if (starts("logOutput_dir")) line = "logOutput_dir=icp_out";
    else if (starts("SHOW_PROGRESS_3D_REAL_TIME=") || starts("SHOW_PROGRESS_3D_REAL_TIME ")) line = "SHOW_PROGRESS_3D_REAL_TIME=0";
    else if (starts("SAVE_3D_SCENE")) line = "SAVE_3D_SCENE=0";
    out << line << "\n";
  }
  return out.str();
}

std::string fileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// One timed run of `argv` in `cwd` (repeat number `i` of `row`): keeps the
// least-CPU run and checks that it wrote the same `output` file as the first.
struct Timed {
  Timed(Row& r, std::vector<std::string> a, std::string c, std::string log, std::string out)
      : row(r), argv(std::move(a)), cwd(std::move(c)), log_prefix(std::move(log)), output(std::move(out)) {}
  Row& row;
  std::vector<std::string> argv;
  std::string cwd, log_prefix, output;
  std::string first;
  bool failed = false;
  double cpu_total_s = 0;
  void runOnce() {
    const int i = row.repeats;
    fs::remove(output);
    const ChildResult r = runChild(argv, cwd, log_prefix + "." + std::to_string(i) + ".log");
    const std::string bytes = fileBytes(output);
    if (i == 0) first = bytes;
    else if (bytes != first && row.nondeterministic.empty())
      row.nondeterministic = "repeat " + std::to_string(i + 1) + " wrote a different " + fs::path(output).filename().string();
    if (r.exit_code != 0) {
      if (!failed) row.run = r;  // a failure is reported, not hidden by a faster repeat
      failed = true;
    } else if (!failed && (i == 0 || r.cpu_seconds < row.run.cpu_seconds)) {
      row.run = r;
    }
    row.cpu_min_s = i == 0 ? r.cpu_seconds : std::min(row.cpu_min_s, r.cpu_seconds);
    row.cpu_max_s = i == 0 ? r.cpu_seconds : std::max(row.cpu_max_s, r.cpu_seconds);
    cpu_total_s += r.cpu_seconds;
    ++row.repeats;
  }
};

/// How many runs each timed method gets: at least `min_runs`, and more (up to
/// `max_runs`) until it has spent `min_cpu_s` of CPU on the log, so that a
/// sub-second log's best run is not one lucky or unlucky draw.
struct RepeatRule {
  int min_runs = 3;
  int max_runs = 10;
  double min_cpu_s = 5.0;
  bool wantsMore(const Timed& t) const {
    if (t.row.repeats >= max_runs) return false;
    return t.row.repeats < min_runs || t.cpu_total_s < min_cpu_s;
  }
};

// The methods run alternately (A B A B ...), so a change of the machine's
// load during the log meets both alike, and equally often: a round runs every
// method while any of them wants more (best of N favours the larger N).
void timeAlternately(std::vector<Timed*> methods, const RepeatRule& rule) {
  const auto wants = [&] {
    return std::any_of(methods.begin(), methods.end(), [&](const Timed* m) { return rule.wantsMore(*m); });
  };
  while (wants())
    for (Timed* m : methods) m->runOnce();
}

std::vector<Row> runDataset(const Dataset& d, const std::string& work, const RepeatRule& rule) {
  fs::create_directories(work);
  std::vector<Row> rows;
  Row odo;
  odo.method = "odometry only";
  score(odo, odometryTrajectory(d.log), d);
  rows.push_back(odo);

  const std::string rawlog = work + "/input.rawlog";
  runChild({SLAMNAV_EXE, "convert", d.log, rawlog}, work, work + "/convert.log");
  std::ofstream(work + "/icp-slam.ini") << icpSlamIni(rawlog);
  Row icp;
  icp.method = "MRPT icp-slam (LM)";
  Row ours;
  ours.method = "slamnav map";
  Timed t_icp{icp, {"icp-slam", "icp-slam.ini"}, work, work + "/icp-slam", work + "/icp_out/log_estimated_path.txt"};
  Timed t_ours{ours,
               {SLAMNAV_EXE, "map", "--config", kSource + "/ini/slam-2d.ini", "--input", d.log, "--out", work + "/slamnav"},
               work,
               work + "/slamnav",
               work + "/slamnav/trajectory.tum"};
  timeAlternately({&t_icp, &t_ours}, rule);
  score(icp, icpSlamTrajectory(rawlog, work + "/icp_out/log_estimated_path.txt"), d);
  rows.push_back(icp);
  score(ours, eval::readTum(work + "/slamnav/trajectory.tum"), d);
  rows.push_back(ours);
  return rows;
}

std::string fmt(const std::optional<double>& v, const char* f = "%.3f") {
  if (!v) return "–";
  char b[32];
  std::snprintf(b, sizeof b, f, *v);
  return b;
}

std::string tableRows(const Dataset& d, const std::vector<Row>& rows) {
  const Row& icp = rows[1];
  std::ostringstream o;
  for (const Row& r : rows) {
    // Rates per CPU second of the child (user + system): the machine is shared,
    // and wall time measures the neighbours' load as much as the program.
    const bool timed = r.run.cpu_seconds > 0;
    const double rate = timed ? static_cast<double>(r.scans) / r.run.cpu_seconds : 0;
    const double icp_rate = icp.run.cpu_seconds > 0 ? static_cast<double>(icp.scans) / icp.run.cpu_seconds : 0;
    std::string rel = "–";
    if (r.rel_t_mean)
      rel = fmt(r.rel_t_mean, "%.4f") + " ± " + fmt(r.rel_t_std, "%.4f") + " m / " + fmt(r.rel_r_mean, "%.2f") +
            " ± " + fmt(r.rel_r_std, "%.2f") + "°";
    // Slowest–fastest rate over the repeats, and the ratio's range when
    // each side's slowest meets the other's fastest.
    std::string spread = "–", ratio_spread = "–";
    if (timed && r.cpu_min_s > 0)
      spread = fmt(static_cast<double>(r.scans) / r.cpu_max_s, "%.0f") + "–" +
               fmt(static_cast<double>(r.scans) / r.cpu_min_s, "%.0f");
    if (timed && &r != &icp && icp.cpu_min_s > 0 && r.cpu_min_s > 0)
      ratio_spread = fmt((icp.cpu_min_s / icp.scans) / (r.cpu_max_s / r.scans), "%.2f") + "–" +
                     fmt((icp.cpu_max_s / icp.scans) / (r.cpu_min_s / r.scans), "%.2f");
    std::string note = r.run.exit_code > 0 ? "exit " + std::to_string(r.run.exit_code) : "";
    if (!r.nondeterministic.empty()) note += (note.empty() ? "" : "; ") + std::string("NONDETERMINISTIC: ") + r.nondeterministic;
    o << "| " << d.name << " | " << r.method << " | " << r.scans << " | " << fmt(r.ate_m) << " | "
      << (r.ate_m && icp.ate_m && *icp.ate_m > 0 ? fmt(*r.ate_m / *icp.ate_m, "%.2f") : "–") << " | " << rel
      << " | " << (timed ? fmt(rate, "%.0f") : "–") << " | " << spread << " | "
      << (timed ? fmt(r.run.seconds, "%.2f") : "–") << " | " << (timed && icp_rate > 0 ? fmt(rate / icp_rate, "%.2f") : "–")
      << " | " << ratio_spread << " | " << (timed ? std::to_string(r.repeats) : "–") << " | "
      << (timed ? fmt(r.run.peak_rss_mib, "%.0f") : "–") << " | " << note << " |\n";
  }
  return o.str();
}
}  // namespace

int main(int argc, char** argv) {
  std::string only, work = "/tmp/slamnav-bench-slam2d";
  RepeatRule rule;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      std::cout << "bench_slam2d [--only NAME] [--work DIR] [--repeats N] [--max-repeats N] [--min-cpu-s S]\n"
                   "  --only NAME   only the logs whose name contains NAME (docs/benchmarks.md is then left alone)\n"
                   "  --work DIR    scratch folder (default /tmp/slamnav-bench-slam2d)\n"
                   "  --repeats N   at least N timed runs per method and log, best CPU reported (default 3)\n"
                   "  --max-repeats N  at most N runs (default 10) ...\n"
                   "  --min-cpu-s S    ... while a method has spent less than S CPU seconds on the log (default 5)\n";
      return 0;
    }
    if (i + 1 >= argc) {
      std::cerr << "bench_slam2d: " << a << " needs a value (see --help)\n";
      return 1;
    }
    const std::string v = argv[++i];
    if (a == "--only") only = v;
    else if (a == "--work") work = v;
    else if (a == "--repeats" || a == "--max-repeats") {
      const int n = std::atoi(v.c_str());
      if (n < 1) {
        std::cerr << "bench_slam2d: " << a << " must be >= 1, got '" << v << "'\n";
        return 1;
      }
      (a == "--repeats" ? rule.min_runs : rule.max_runs) = n;
    } else if (a == "--min-cpu-s") {
      char* end = nullptr;
      rule.min_cpu_s = std::strtod(v.c_str(), &end);
      if (end == v.c_str() || *end != '\0' || !(rule.min_cpu_s >= 0)) {
        std::cerr << "bench_slam2d: --min-cpu-s must be a number >= 0, got '" << v << "'\n";
        return 1;
      }
    } else {
      std::cerr << "bench_slam2d: unknown option " << a << " (see --help)\n";
      return 1;
    }
  }
  const auto t0 = std::chrono::steady_clock::now();
  std::ostringstream table;
  table << "## 2D SLAM: slamnav map vs MRPT icp-slam\n\n"
        << "Reproduce: `build/bin/bench_slam2d` (after `bash .ci/setup.sh`; about 3.7 min on the idle 2-core machine). "
           "Same default `ini/slam-2d.ini` for "
           "every log; icp-slam runs `icp-slam_demo_LM.ini` on `slamnav convert`'s rawlog of the same log. ATE: RMSE "
           "after planar alignment over every ground-truth stamp; relations: Kümmerle et al. 2009 metric (ACES). "
           "Ratios are to icp-slam (ATE: lower is better; rate: higher is better). scans/s is per CPU second of the "
           "process (user + system): the 2-core machine is shared, so wall "
           "time, also given, depends on the neighbours' load. icp-slam and slamnav map run alternately and equally often on every log, "
        << rule.min_runs << " times or more: until each has spent " << rule.min_cpu_s << " s of CPU on the log, at most "
        << rule.max_runs
        << " runs (`runs` column; a sub-second log's best run is then not one lucky draw): scans/s, wall s and rate / icp-slam are the best run's (least CPU) "
           "for both; the spreads give slowest–fastest scans/s and the ratio's range from our slowest against "
           "icp-slam's fastest to the reverse. Every repeat wrote the same trajectory byte for byte (the bench "
           "checks it and fails otherwise).\n\n"
        << "| log | method | scans | ATE m | ATE / icp-slam | relations (trans / rot) | scans/s | scans/s spread | wall s | "
           "rate / icp-slam | ratio spread | runs | peak RSS MiB | note |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  bool deterministic = true;
  for (const Dataset& d : datasets()) {
    if (!only.empty() && d.name.find(only) == std::string::npos) continue;
    std::cerr << "bench_slam2d: " << d.name << "\n";
    std::string dir = d.name;
    for (auto& ch : dir)
      if (ch == '/') ch = '_';
    const auto rows = runDataset(d, work + "/" + dir, rule);
    for (const Row& r : rows)
      if (!r.nondeterministic.empty()) {
        deterministic = false;
        std::cerr << "bench_slam2d: ERROR: " << d.name << " " << r.method << ": " << r.nondeterministic << "\n";
      }
    table << tableRows(d, rows);
  }
  std::cout << table.str();
  std::cerr << "bench_slam2d: "
            << std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() << " s wall\n";
  if (!deterministic) {
    std::cerr << "bench_slam2d: repeated runs disagree: docs/benchmarks.md left alone\n";
    return 2;
  }
  if (only.empty()) common::replaceMarkedSection(kSource + "/docs/benchmarks.md", "slam2d", table.str());
  return 0;
}
