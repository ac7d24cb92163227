// End to end: `slamnav simulate` writes a short 3D run (VLP-16 packets, IMU
// 200 Hz, GPS 5 Hz, ground truth) from the test's own scenario, `slamnav map
// --config ini/lio-3d.ini` maps it; the trajectory is within a ground-truth
// bound, every sweep has a pose and every output is written. A truncated copy
// of the log still writes everything read before the cut (exit code 1).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "slamnav/eval/AbsoluteTrajectoryError.h"
#include "slamnav/eval/TumFile.h"

namespace fs = std::filesystem;
using namespace slamnav;

namespace {
std::string tmp() {
  const char* t = std::getenv("TMPDIR");
  return t ? t : "/tmp";
}
int run(const std::string& args) {
  const std::string cmd = std::string(SLAMNAV_EXE) + " " + args + " > /dev/null 2>&1";
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}
std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
/// SE(3)-aligned ATE of a run (asserts it could be computed).
eval::AteResult se3Ate(const eval::Trajectory& est, const eval::Trajectory& gt) {
  eval::AteParams p;
  p.alignment = eval::Alignment::Se3;
  const eval::AteResult ate = eval::computeAte(est, gt, p);
  EXPECT_TRUE(ate.ok());
  return ate;
}
/// ini/lio-3d.ini with some keys replaced: {"[section]", "key", "value"}, written to `path`.
struct IniEdit {
  std::string section, key, value;
};
void writeShippedIniWith(const std::string& path, const std::vector<IniEdit>& edits) {
  std::istringstream in(read(std::string(SLAMNAV_SOURCE_DIR) + "/ini/lio-3d.ini"));
  std::ostringstream ini;
  std::string line, section;
  while (std::getline(in, line)) {
    if (!line.empty() && line[0] == '[') section = line;
    for (const IniEdit& e : edits)
      if (section == e.section && line.rfind(e.key + " =", 0) == 0) line = e.key + " = " + e.value;
    ini << line << "\n";
  }
  std::ofstream(path) << ini.str();
}

class Lio3DSim : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = tmp() + "/lio3d_sim";
    fs::create_directories(dir_);
    log_ = dir_ + "/short.rawlog";
    const std::string scenario = std::string(SLAMNAV_SOURCE_DIR) + "/tests/integration/slam3d/short-parking.ini";
    ASSERT_EQ(run("simulate --scenario " + scenario + " --out " + log_), 0);
  }
  static std::string dir_, log_;
};
std::string Lio3DSim::dir_, Lio3DSim::log_;

// Both corridor tests read one simulated short corridor.
class Lio3DCorridor : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = tmp() + "/lio3d_corridor";
    fs::create_directories(dir_);
    log_ = dir_ + "/corridor.rawlog";
    ASSERT_EQ(run("simulate --scenario " + std::string(SLAMNAV_SOURCE_DIR) +
                  "/tests/integration/slam3d/short-corridor.ini --out " + log_),
              0);
  }
  static std::string dir_, log_;
};
std::string Lio3DCorridor::dir_, Lio3DCorridor::log_;
}  // namespace

TEST_F(Lio3DSim, MapsAShortRunWithinTheGroundTruthBound) {
  const std::string out = dir_ + "/map";
  ASSERT_EQ(run("map --config " + std::string(SLAMNAV_SOURCE_DIR) + "/ini/lio-3d.ini --input " + log_ + " --out " + out), 0);
  for (const char* f : {"trajectory.tum", "keyframes.tum", "graph.g2o", "map.pcd", "map.ply", "scene.3Dscene",
                        "map.simplemap", "loop_closures.csv", "effective.ini", "report.json"})
    EXPECT_TRUE(fs::exists(out + "/" + f)) << f;
  const eval::Trajectory est = eval::readTum(out + "/trajectory.tum");
  const eval::Trajectory gt = eval::readTum(log_ + ".gt.tum");
  EXPECT_EQ(est.size(), gt.size());  // a pose for every sweep
  const eval::AteResult ate = se3Ate(est, gt);
  std::printf("SE(3) ATE %.4f m, %.3f deg\n", ate.translation_m.rmse, ate.rotation_deg.rmse);
  // Measured 0.046 m, 0.49 deg over ~30 m with a turn with the shipped voxel-plane normals
  // ([local_map3d] normal_neighbours = 0); k-NN normals gave 0.031 m, 0.23 deg here but fit ring
  // lines on longer runs (campus lidar only: 39 m vs 0.07 m ATE).
  EXPECT_LT(ate.translation_m.rmse, 0.06);
  EXPECT_LT(ate.rotation_deg.rmse, 0.6);
  // Without alignment too: the map frame is gravity-aligned and the GNSS factors tie it to ENU.
  eval::AteParams p;
  p.alignment = eval::Alignment::None;
  EXPECT_LT(eval::computeAte(est, gt, p).translation_m.rmse, 0.3);
  const std::string report = read(out + "/report.json");
  EXPECT_NE(report.find("\"imu_static_init\": \"ok\""), std::string::npos) << report;
  EXPECT_NE(report.find("\"gnss_aligned\": true"), std::string::npos) << report;
  EXPECT_EQ(read(out + "/map.pcd").rfind("# .PCD v0.7", 0), 0u);
}

TEST_F(Lio3DSim, TruncatedLogKeepsWhatWasRead) {
  const std::string cut = dir_ + "/cut.rawlog";
  {
    const std::string all = read(log_);
    std::ofstream(cut, std::ios::binary).write(all.data(), static_cast<std::streamsize>(all.size() / 3));
  }
  const std::string out = dir_ + "/cut";
  EXPECT_EQ(run("map --config " + std::string(SLAMNAV_SOURCE_DIR) + "/ini/lio-3d.ini --input " + cut + " --out " + out), 1);
  const eval::Trajectory est = eval::readTum(out + "/trajectory.tum");
  EXPECT_GT(est.size(), 10u);
  EXPECT_TRUE(fs::exists(out + "/map.pcd"));
  EXPECT_NE(read(out + "/report.json").find("\"complete\": false"), std::string::npos);
}

// The degenerate corridor (featureless walls along the driving axis): the lidar cannot observe
// the motion along it, the front end keeps the wheel prediction there and the graph lets the
// wheel / IMU factors carry it. Without that the estimate either stays put (the registration
// sticks to the map: 0 m of 24) or runs away along the axis (IMU only: the full corridor's
// 366 m ATE): both fail the bounds below.
TEST_F(Lio3DCorridor, StaysWithinABoundAlongTheAxis) {
  const std::string& dir = dir_;
  const std::string& log = log_;
  const std::string out = dir + "/map";
  ASSERT_EQ(run("map --config " + std::string(SLAMNAV_SOURCE_DIR) + "/ini/lio-3d.ini --input " + log + " --out " + out), 0);
  const eval::Trajectory est = eval::readTum(out + "/trajectory.tum");
  const eval::Trajectory gt = eval::readTum(log + ".gt.tum");
  ASSERT_EQ(est.size(), gt.size());
  ASSERT_GT(est.size(), 10u);
  // Along the axis, no alignment: the map frame starts at the ground truth's origin, yaw 0 (+x).
  const double gt_x = gt[gt.size() - 1].t_world_body.x() - gt[0].t_world_body.x();
  const double est_x = est[est.size() - 1].t_world_body.x() - est[0].t_world_body.x();
  std::printf("corridor: travelled %.3f m, estimated %.3f m\n", gt_x, est_x);
  EXPECT_GT(gt_x, 20.0);
  // Measured 23.40 of 24.00 m: the first metres of the ramp are lost while the front end does not
  // flag the corridor yet (no wheel factor on those edges); the wheels' scale error is 1 %.
  EXPECT_LT(std::abs(est_x - gt_x), 1.0);
  const eval::AteResult ate = se3Ate(est, gt);
  std::printf("corridor SE(3) ATE %.4f m\n", ate.translation_m.rmse);
  EXPECT_LT(ate.translation_m.rmse, 0.4);  // measured 0.25 m
  const std::string report = read(out + "/report.json");
  EXPECT_EQ(report.find("\"degenerate_sweeps\": 0,"), std::string::npos) << "the corridor is degenerate";
  EXPECT_EQ(report.find("\"wheel_factors\": 0,"), std::string::npos) << report;
  EXPECT_TRUE(fs::exists(out + "/degeneracy.csv"));
}

// The same corridor with the IMU alone (no wheels): along the axis the lidar measures nothing, so
// the estimate there is the IMU's dead reckoning from the velocity the filter had when the
// registration still saw motion (the static start: at rest). Before the IMU velocity filter the
// translation along the axis was the front end's constant velocity of its own kept poses:
// [lio3d] imu_translation = false here gives a travel error of metres (see the printout).
TEST_F(Lio3DCorridor, ImuAloneCarriesTheAxis) {
  const std::string& dir = dir_;
  const std::string& log = log_;
  const eval::Trajectory gt = eval::readTum(log + ".gt.tum");
  const double gt_x = gt[gt.size() - 1].t_world_body.x() - gt[0].t_world_body.x();
  auto travelError = [&](const std::string& name, bool imu_translation) {
    writeShippedIniWith(dir + "/" + name + ".ini", {{"[lio3d]", "use_wheel_odometry", "false"},
                                                    {"[lio3d]", "imu_translation", imu_translation ? "true" : "false"}});
    const std::string out = dir + "/" + name;
    EXPECT_EQ(run("map --config " + out + ".ini --input " + log + " --out " + out), 0);
    const eval::Trajectory est = eval::readTum(out + "/trajectory.tum");
    EXPECT_EQ(est.size(), gt.size());
    if (est.size() < 2) return 1e9;
    const double est_x = est[est.size() - 1].t_world_body.x() - est[0].t_world_body.x();
    const eval::AteResult ate = se3Ate(est, gt);
    std::printf("corridor IMU only, imu_translation %d: travelled %.3f m, estimated %.3f m, SE(3) ATE %.3f m\n",
                int(imu_translation), gt_x, est_x, ate.translation_m.rmse);
    const std::string report = read(out + "/report.json");
    EXPECT_EQ(report.find("\"degenerate_sweeps\": 0,"), std::string::npos) << "the corridor is degenerate";
    EXPECT_NE(report.find("\"wheel_readings\": 0,"), std::string::npos) << "no wheels in this run";
    return std::abs(est_x - gt_x);
  };
  const double with_filter = travelError("imu", true);
  // Measured 1.00 m short of 24 (ATE 0.3 m): an acceleration error of ~0.008 m/s^2 from the ramp on,
  // what the scenario's accelerometer bias random walk (0.003 m/s^2/sqrt(s)) allows: ~0.6 m (1 sigma)
  // over the 15 s of motion, nothing along the axis to estimate it from. Constant velocity: 20.6 m.
  EXPECT_LT(with_filter, 1.5);
  const double constant_velocity = travelError("cv", false);
  EXPECT_GT(constant_velocity, 2.0 * with_filter) << "the constant-velocity path is expected to do worse here";
}

// A short loop back past the start with the loop search as shipped (every 2nd keyframe, the last
// candidate submap reused, 1 m query voxel) except [loop3d] min_separation_s = 10 (the run is 28 s)
// and only 5 keyframe clouds in memory: the loop is found and verified against keyframe clouds read
// back from the spill file, the in-memory part stays within those 5 clouds, and the loop keeps the
// trajectory within the ground-truth bound.
TEST(Lio3DLoop, ClosesTheLoopWithSpilledKeyframeClouds) {
  const std::string dir = tmp() + "/lio3d_loop";
  fs::create_directories(dir);
  const std::string log = dir + "/loop.rawlog";
  ASSERT_EQ(run("simulate --scenario " + std::string(SLAMNAV_SOURCE_DIR) + "/tests/integration/slam3d/short-loop.ini --out " +
                log),
            0);
  writeShippedIniWith(dir + "/loop.ini",
                      {{"[loop3d]", "min_separation_s", "10"}, {"[lio3d]", "keyframe_clouds_in_memory", "5"}});
  const std::string out = dir + "/map";
  ASSERT_EQ(run("map --config " + dir + "/loop.ini --input " + log + " --out " + out), 0);
  const std::string report = read(out + "/report.json");
  auto number = [&](const std::string& key) {
    const auto at = report.find("\"" + key + "\": ");
    return at == std::string::npos ? -1.0 : std::stod(report.substr(at + key.size() + 4));
  };
  // Measured: 37 searches, 7 candidates, 7 accepted (queries 62..74 against keyframes 0 and 6).
  EXPECT_GE(number("loops_accepted"), 3.0) << report;
  EXPECT_EQ(number("loops_rejected"), 0.0) << report;
  // 76 keyframes of ~12 k points: 3.5 MiB in all, 0.2 in memory (5 clouds), the rest spilled.
  const double total = number("keyframe_cloud_mib"), in_memory = number("keyframe_cloud_mib_in_memory");
  const double keyframes = number("keyframes");
  ASSERT_GT(keyframes, 20.0);
  EXPECT_LE(in_memory, 5.0 * total / keyframes * 2.0) << "more than 5 keyframe clouds kept in memory";
  EXPECT_NEAR(number("keyframe_cloud_mib_spilled"), total - in_memory, 1e-3);
  const eval::Trajectory est = eval::readTum(out + "/trajectory.tum");
  const eval::Trajectory gt = eval::readTum(log + ".gt.tum");
  ASSERT_EQ(est.size(), gt.size());
  const eval::AteResult ate = se3Ate(est, gt);
  std::printf("loop: SE(3) ATE %.4f m\n", ate.translation_m.rmse);
  EXPECT_LT(ate.translation_m.rmse, 0.1);  // measured 0.041 m
  EXPECT_TRUE(fs::exists(out + "/map.pcd"));
  EXPECT_GT(fs::file_size(out + "/map.pcd"), 100000u);  // the map is built from the spilled clouds too
}
