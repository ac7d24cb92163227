// 2D SLAM benchmark, one run, same logs: slamnav map vs MRPT icp-slam (its _LM
// config, on our rawlog conversion of the log) vs the log's own odometry.
// Reports ATE, the Kümmerle relations error (ACES), scans/s, peak RSS and the
// ratios to icp-slam, and writes the table into docs/benchmarks.md.
//
//   build/bin/bench_slam2d [--only NAME] [--work DIR]
#include <mrpt/io/CFileGZInputStream.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CRawlog.h>
#include <mrpt/serialization/CArchive.h>

#include <cstdio>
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
  ChildResult run;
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

std::vector<Row> runDataset(const Dataset& d, const std::string& work) {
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
  icp.run = runChild({"icp-slam", "icp-slam.ini"}, work, work + "/icp-slam.log");
  score(icp, icpSlamTrajectory(rawlog, work + "/icp_out/log_estimated_path.txt"), d);
  rows.push_back(icp);

  Row ours;
  ours.method = "slamnav map";
  ours.run = runChild({SLAMNAV_EXE, "map", "--config", kSource + "/ini/slam-2d.ini", "--input", d.log, "--out",
                       work + "/slamnav"},
                      work, work + "/slamnav.log");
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
    o << "| " << d.name << " | " << r.method << " | " << r.scans << " | " << fmt(r.ate_m) << " | "
      << (r.ate_m && icp.ate_m && *icp.ate_m > 0 ? fmt(*r.ate_m / *icp.ate_m, "%.2f") : "–") << " | " << rel
      << " | " << (timed ? fmt(rate, "%.0f") : "–") << " | " << (timed ? fmt(r.run.seconds, "%.2f") : "–") << " | "
      << (timed && icp_rate > 0 ? fmt(rate / icp_rate, "%.2f") : "–") << " | "
      << (timed ? fmt(r.run.peak_rss_mib, "%.0f") : "–") << " | " << (r.run.exit_code > 0 ? "exit " + std::to_string(r.run.exit_code) : "")
      << " |\n";
  }
  return o.str();
}
}  // namespace

int main(int argc, char** argv) {
  std::string only, work = "/tmp/slamnav-bench-slam2d";
  for (int i = 1; i + 1 < argc; i += 2) {
    if (std::string(argv[i]) == "--only") only = argv[i + 1];
    if (std::string(argv[i]) == "--work") work = argv[i + 1];
  }
  std::ostringstream table;
  table << "## 2D SLAM: slamnav map vs MRPT icp-slam\n\n"
        << "Reproduce: `build/bin/bench_slam2d` (after `bash .ci/setup.sh`). Same default `ini/slam-2d.ini` for "
           "every log; icp-slam runs `icp-slam_demo_LM.ini` on `slamnav convert`'s rawlog of the same log. ATE: RMSE "
           "after planar alignment over every ground-truth stamp; relations: Kümmerle et al. 2009 metric (ACES). "
           "Ratios are to icp-slam (ATE: lower is better; rate: higher is better). scans/s is per CPU second of the "
           "process (user + system): the 2-core machine is shared, so wall "
           "time, also given, depends on the neighbours' load).\n\n"
        << "| log | method | scans | ATE m | ATE / icp-slam | relations (trans / rot) | scans/s | wall s | rate / icp-slam | "
           "peak RSS MiB | note |\n|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const Dataset& d : datasets()) {
    if (!only.empty() && d.name.find(only) == std::string::npos) continue;
    std::cerr << "bench_slam2d: " << d.name << "\n";
    std::string dir = d.name;
    for (auto& ch : dir)
      if (ch == '/') ch = '_';
    table << tableRows(d, runDataset(d, work + "/" + dir));
  }
  std::cout << table.str();
  if (only.empty()) common::replaceMarkedSection(kSource + "/docs/benchmarks.md", "slam2d", table.str());
  return 0;
}
