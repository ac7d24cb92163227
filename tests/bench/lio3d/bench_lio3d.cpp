// Benchmark of the 3D lidar-inertial pipeline on the simulated sequences:
// `slamnav map --config ini/lio-3d.ini` with [lio3d] switched between lidar
// only, + IMU, + IMU + loop closure and + IMU + GPS + loop closure, on the
// same rawlogs in one run: KITTI relative translational error (100..800 m
// segments), SE(3)-aligned ATE, per-sweep time and rate, peak RSS and the
// largest local map. Writes the `lio3d` section of docs/benchmarks.md.
//
//   bench_lio3d [--data DIR] [--sequences parking,campus,...] [--no-write]
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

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
int run(const std::string& args) {
  const int rc = std::system((std::string(SLAMNAV_EXE) + " " + args + " > /dev/null 2>&1").c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}
/// ini/lio-3d.ini with [lio3d] use_imu / use_gnss / loop_closure set.
std::string variant(bool imu, bool gnss, bool loop) {
  std::istringstream in(read(std::string(SLAMNAV_SOURCE_DIR) + "/ini/lio-3d.ini"));
  std::ostringstream out;
  std::string line, section;
  auto b = [](bool v) { return v ? "true" : "false"; };
  while (std::getline(in, line)) {
    if (!line.empty() && line[0] == '[') section = line;
    if (section == "[lio3d]" && line.rfind("use_imu =", 0) == 0) line = std::string("use_imu = ") + b(imu);
    if (section == "[lio3d]" && line.rfind("use_gnss =", 0) == 0) line = std::string("use_gnss = ") + b(gnss);
    if (section == "[lio3d]" && line.rfind("loop_closure =", 0) == 0) line = std::string("loop_closure = ") + b(loop);
    out << line << "\n";
  }
  return out.str();
}
struct Config {
  const char* name;
  bool imu, gnss, loop;
};
}  // namespace

int main(int argc, char** argv) {
  std::string data = "/tmp/lio3d-bench";
  std::vector<std::string> sequences = {"parking", "campus"};
  bool write = true;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--data" && i + 1 < argc) data = argv[++i];
    else if (a == "--sequences" && i + 1 < argc) {
      sequences.clear();
      std::stringstream ss(argv[++i]);
      for (std::string s; std::getline(ss, s, ',');) sequences.push_back(s);
    } else if (a == "--no-write") write = false;
    else {
      std::cerr << "usage: bench_lio3d [--data DIR] [--sequences parking,campus,...] [--no-write]\n";
      return 2;
    }
  }
  fs::create_directories(data);
  const std::vector<Config> configs = {{"lidar only", false, false, false},
                                       {"+ IMU", true, false, false},
                                       {"+ IMU + loops", true, false, true},
                                       {"+ IMU + GPS + loops", true, true, true}};
  std::ostringstream table;
  table << "| sequence | configuration | sweeps | KITTI t-err % (segments) | ATE RMSE m (SE3) | ATE max m | loops | GPS factors "
           "| ms / sweep (mean) | Hz | peak RSS MiB | max local map pts |\n|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& seq : sequences) {
    const std::string log = data + "/3d-" + seq + ".rawlog";
    if (!fs::exists(log)) {
      std::cout << "simulating " << seq << " ...\n";
      if (run("simulate --scenario " + std::string(SLAMNAV_SOURCE_DIR) + "/scenarios/3d-" + seq + ".ini --out " + log)) {
        std::cerr << "cannot simulate " << seq << "\n";
        return 1;
      }
    }
    const eval::Trajectory gt = eval::readTum(log + ".gt.tum");
    const bool has_gps = std::regex_search(read(log + ".effective.ini"), std::regex("\\[gps\\][^\\[]*\nenabled = true"));
    for (const auto& c : configs) {
      if (c.gnss && !has_gps) continue;
      const std::string out = data + "/out-" + seq + "-" + std::to_string(c.imu) + std::to_string(c.gnss) +
                              std::to_string(c.loop);
      fs::create_directories(out);
      const std::string ini = out + ".ini";
      std::ofstream(ini) << variant(c.imu, c.gnss, c.loop);
      std::cout << seq << " / " << c.name << " ..." << std::flush;
      const int rc = run("map --config " + ini + " --input " + log + " --out " + out);
      const std::string rep = read(out + "/report.json");
      const eval::Trajectory est = eval::readTum(out + "/trajectory.tum");
      eval::AteParams ap;
      ap.alignment = eval::Alignment::Se3;
      const eval::AteResult ate = eval::computeAte(est, gt, ap);
      const eval::KittiResult k = eval::computeKittiError(est, gt);
      const double ms = 1000.0 * number(rep, "sweep_seconds_mean");
      char row[512];
      std::snprintf(row, sizeof row, "| %s | %s | %.0f | %.2f (%zu) | %.3f | %.3f | %.0f | %.0f | %.1f | %.1f | %.0f | %.0f |\n",
                    seq.c_str(), c.name, number(rep, "sweeps"), k.translation_pct, k.segments,
                    ate.translation_m.rmse, ate.translation_m.max, number(rep, "loops_accepted"),
                    number(rep, "gnss_factors"), ms, 1000.0 / ms, number(rep, "peak_rss_mib"),
                    number(rep, "max_local_map_points"));
      table << row;
      std::cout << " rc " << rc << (flag(rep, "complete") ? "" : " (incomplete)") << "\n" << row;
    }
  }
  std::ostringstream section;
  section << "## 3D lidar-inertial SLAM (simulated sequences)\n\n"
          << "`slamnav map --config ini/lio-3d.ini` on the `slamnav simulate` sequences (VLP-16 packets 10 Hz with "
             "per-point time and motion during the sweep, IMU 200 Hz with bias random walk, GPS 5 Hz with 2 % outliers "
             "on campus), [lio3d] use_imu / use_gnss / loop_closure switched per row, everything else as shipped. "
             "KITTI t-err: the devkit's relative translational error over 100..800 m ground-truth segments (only "
             "lengths the sequence has). ms / sweep: wall time of the whole per-sweep step (deskew, preprocess, "
             "registration, keyframe graph update, loop search) on this shared 2-core machine, single thread.\n\n"
          << table.str()
          << "\nNo PCL frame-to-frame baseline in this table (see the odometry3d section for ours vs PCL NDT/ICP "
             "frame-to-frame on the same kind of sweeps).\n\nReproduce:\n\n```bash\n"
             "cmake -S . -B build -DSLAMNAV_BUILD_BENCHMARKS=ON && cmake --build build -j2 --target bench_lio3d\n"
             "build/bin/bench_lio3d --data /tmp/lio3d-bench --sequences ";
  for (std::size_t i = 0; i < sequences.size(); ++i) section << (i ? "," : "") << sequences[i];
  section << "\n```\n";
  if (write) common::replaceMarkedSection(std::string(SLAMNAV_SOURCE_DIR) + "/docs/benchmarks.md", "lio3d", section.str());
  std::cout << section.str();
  return 0;
}
