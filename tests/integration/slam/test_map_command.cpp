// End-to-end checks of `slamnav map` on real logs: accuracy against ground
// truth, every output written, partial results on bad input, strict config.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "slamnav/eval/AbsoluteTrajectoryError.h"
#include "slamnav/eval/TumFile.h"

namespace fs = std::filesystem;

namespace {
const std::string kExe = SLAMNAV_EXE;
const std::string kShared = SLAMNAV_SHARED_DATASETS;
const std::string kMrpt = SLAMNAV_MRPT_DATASETS;
const std::string kIni = std::string(SLAMNAV_SOURCE_DIR) + "/ini/slam-2d.ini";

struct CliRun {
  int exit_code;
  std::string output;
};

CliRun run(const std::string& args) {
  const std::string log = (fs::temp_directory_path() / "slamnav_map_test.log").string();
  const int rc = std::system((kExe + " " + args + " > " + log + " 2>&1").c_str());
  std::ifstream in(log);
  std::stringstream ss;
  ss << in.rdbuf();
  return {WEXITSTATUS(rc), ss.str()};
}

std::string freshDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("slamnav_it_" + name);
  fs::remove_all(d);
  return d.string();
}

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
}  // namespace

TEST(MapCommand, Freiburg101WithinGroundTruthBound) {
  const std::string out = freshDir("fr101");
  const CliRun r = run("map --config " + kIni + " --input " + kShared + "/carmen/freiburg-101.log.gz --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto est = slamnav::eval::readTum(out + "/trajectory.tum");
  const auto gt = slamnav::eval::readTum(kShared + "/carmen/freiburg-101.gt.tum");
  EXPECT_EQ(est.size(), gt.size());  // a pose for every scan
  const auto ate = slamnav::eval::computeAte(est, gt, {});
  // Odometry alone is 9.6 m ATE on this log.
  EXPECT_LT(ate.translation_m.rmse, 0.15) << r.output;
  for (const char* f : {"keyframes.tum", "graph.g2o", "loop_closures.csv", "effective.ini", "report.json"})
    EXPECT_TRUE(fs::exists(out + "/" + f)) << f;
}

TEST(MapCommand, SenaRawlogGivesEveryScanAPose) {
  const std::string out = freshDir("sena");
  const CliRun r = run("map --config " + kIni + " --input \"" + kMrpt +
                    "/2006-01ENE-21-SENA_Telecom Faculty_one_loop_only.rawlog\" --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // 224 action/sensory-frame pairs plus a first frame without action: 225 scans.
  EXPECT_EQ(slamnav::eval::readTum(out + "/trajectory.tum").size(), 225u);
  EXPECT_NE(slurp(out + "/report.json").find("\"scans\": 225"), std::string::npos);
}

TEST(MapCommand, TruncatedInputStillWritesWhatWasMapped) {
  const std::string dir = freshDir("trunc");
  fs::create_directories(dir);
  const std::string src = kMrpt + "/2006-01ENE-21-SENA_Telecom Faculty_one_loop_only.rawlog";
  const std::string cut = dir + "/cut.rawlog";
  {
    std::ifstream in(src, std::ios::binary);
    std::string data((std::istreambuf_iterator<char>(in)), {});
    std::ofstream(cut, std::ios::binary).write(data.data(), static_cast<std::streamsize>(data.size() / 2));
  }
  const CliRun r = run("map --config " + kIni + " --input " + cut + " --out " + dir + "/out");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("record"), std::string::npos) << r.output;
  const auto est = slamnav::eval::readTum(dir + "/out/trajectory.tum");
  EXPECT_GT(est.size(), 50u);
  EXPECT_LT(est.size(), 224u);
  EXPECT_NE(slurp(dir + "/out/report.json").find("\"complete\": false"), std::string::npos);
}

TEST(MapCommand, UnknownKeyIsRejectedBeforeAnyWork) {
  const std::string dir = freshDir("badkey");
  fs::create_directories(dir);
  std::ofstream(dir + "/bad.ini") << "[graph]\nloop_kernl = huber\n";
  const CliRun r = run("map --config " + dir + "/bad.ini --input " + kShared + "/carmen/seattle.log.gz --out " + dir +
                    "/out");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("bad.ini:2: [graph] loop_kernl: unknown key; did you mean 'loop_kernel'?"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(dir + "/out/trajectory.tum"));
}

TEST(MapCommand, MissingInputIsOneClearLine) {
  const CliRun r = run("map --config " + kIni + " --input /nonexistent/log.clf --out " + freshDir("missing"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("/nonexistent/log.clf"), std::string::npos) << r.output;
}
