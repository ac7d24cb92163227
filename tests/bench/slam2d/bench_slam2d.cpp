// 2D SLAM benchmark, one run, same logs: slamnav map vs MRPT icp-slam (its _LM
// config, on our rawlog conversion of the log) vs the log's own odometry.
// Reports ATE, the Kümmerle relations error (ACES), scans/s, peak RSS and the
// ratios to icp-slam, and writes the table into docs/benchmarks.md.
//
// Each timed method runs --repeats times (default 3) back to back; the rate is
// the best run's (least CPU) for both, the spread column gives the slowest and
// fastest rate. Every repeat must write the same trajectory byte for byte
// (deterministic output): if not, the bench says which and exits 2.
//
//   build/bin/bench_slam2d [--only NAME] [--work DIR] [--repeats N]
#include <mrpt/io/CFileGZInputStream.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CRawlog.h>
#include <mrpt/serialization/CArchive.h>

#include <algorithm>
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

// Runs `argv` `repeats` times in `cwd`; keeps the least-CPU run and checks that
// every repeat wrote the same `output` file as the first one.
void timeRepeats(Row& row, int repeats, const std::vector<std::string>& argv, const std::string& cwd,
                 const std::string& log_prefix, const std::string& output) {
  std::string first;
  bool failed = false;
  for (int i = 0; i < repeats; ++i) {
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
    ++row.repeats;
  }
}

std::vector<Row> runDataset(const Dataset& d, const std::string& work, int repeats) {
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
  timeRepeats(icp, repeats, {"icp-slam", "icp-slam.ini"}, work, work + "/icp-slam",
              work + "/icp_out/log_estimated_path.txt");
  score(icp, icpSlamTrajectory(rawlog, work + "/icp_out/log_estimated_path.txt"), d);
  rows.push_back(icp);

  Row ours;
  ours.method = "slamnav map";
  timeRepeats(ours, repeats,
              {SLAMNAV_EXE, "map", "--config", kSource + "/ini/slam-2d.ini", "--input", d.log, "--out", work + "/slamnav"},
              work, work + "/slamnav", work + "/slamnav/trajectory.tum");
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
      << " | " << ratio_spread << " | " << (timed ? fmt(r.run.peak_rss_mib, "%.0f") : "–") << " | " << note << " |\n";
  }
  return o.str();
}
}  // namespace

int main(int argc, char** argv) {
  std::string only, work = "/tmp/slamnav-bench-slam2d";
  int repeats = 3;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      std::cout << "bench_slam2d [--only NAME] [--work DIR] [--repeats N]\n"
                   "  --only NAME   only the logs whose name contains NAME (docs/benchmarks.md is then left alone)\n"
                   "  --work DIR    scratch folder (default /tmp/slamnav-bench-slam2d)\n"
                   "  --repeats N   timed runs per method and log, best CPU reported (default 3)\n";
      return 0;
    }
    if (i + 1 >= argc) {
      std::cerr << "bench_slam2d: " << a << " needs a value (see --help)\n";
      return 1;
    }
    const std::string v = argv[++i];
    if (a == "--only") only = v;
    else if (a == "--work") work = v;
    else if (a == "--repeats") {
      repeats = std::atoi(v.c_str());
      if (repeats < 1) {
        std::cerr << "bench_slam2d: --repeats must be >= 1, got '" << v << "'\n";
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
        << "Reproduce: `build/bin/bench_slam2d` (after `bash .ci/setup.sh`; about 3 min on the idle 2-core machine, 5.5 min at load 6). "
           "Same default `ini/slam-2d.ini` for "
           "every log; icp-slam runs `icp-slam_demo_LM.ini` on `slamnav convert`'s rawlog of the same log. ATE: RMSE "
           "after planar alignment over every ground-truth stamp; relations: Kümmerle et al. 2009 metric (ACES). "
           "Ratios are to icp-slam (ATE: lower is better; rate: higher is better). scans/s is per CPU second of the "
           "process (user + system): the 2-core machine is shared, so wall "
           "time, also given, depends on the neighbours' load. icp-slam and slamnav map each run "
        << repeats
        << " times back to back on every log: scans/s, wall s and rate / icp-slam are the best run's (least CPU) "
           "for both; the spreads give slowest–fastest scans/s and the ratio's range from our slowest against "
           "icp-slam's fastest to the reverse. Every repeat wrote the same trajectory byte for byte (the bench "
           "checks it and fails otherwise).\n\n"
        << "| log | method | scans | ATE m | ATE / icp-slam | relations (trans / rot) | scans/s | scans/s spread | wall s | "
           "rate / icp-slam | ratio spread | peak RSS MiB | note |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  bool deterministic = true;
  for (const Dataset& d : datasets()) {
    if (!only.empty() && d.name.find(only) == std::string::npos) continue;
    std::cerr << "bench_slam2d: " << d.name << "\n";
    std::string dir = d.name;
    for (auto& ch : dir)
      if (ch == '/') ch = '_';
    const auto rows = runDataset(d, work + "/" + dir, repeats);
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
