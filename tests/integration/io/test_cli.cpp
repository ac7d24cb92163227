// slamnav info / convert as a user runs them.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace {
const std::string kExe = SLAMNAV_EXE;
const std::string kMrpt = SLAMNAV_MRPT_DATASETS;

struct Result {
  int rc = -1;
  std::string out, err;
};

Result run(const std::string& args) {
  const auto dir = std::filesystem::temp_directory_path();
  // ctest runs these tests in parallel processes: one pair of files per test.
  const std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
  const std::string out = (dir / ("slamnav_io_cli_" + name + ".out")).string();
  const std::string err = (dir / ("slamnav_io_cli_" + name + ".err")).string();
  Result r;
  const int status = std::system((kExe + " " + args + " >" + out + " 2>" + err).c_str());
  r.rc = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::stringstream o, e;
  o << std::ifstream(out).rdbuf();
  e << std::ifstream(err).rdbuf();
  r.out = o.str();
  r.err = e.str();
  return r;
}
}  // namespace

TEST(Cli, InfoOnMissingFileFailsWithOneClearLine) {
  const Result r = run("info /nonexistent/intel.clf.gz");
  EXPECT_NE(r.rc, 0);
  EXPECT_NE(r.err.find("/nonexistent/intel.clf.gz"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("no such file"), std::string::npos) << r.err;
  ASSERT_FALSE(r.err.empty());
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;  // exactly one line
  EXPECT_TRUE(r.out.empty());
}

TEST(Cli, InfoJsonAndOutDirectory) {
  const auto dir = std::filesystem::temp_directory_path() / "slamnav_io_cli_info";
  std::filesystem::remove_all(dir);
  const Result r = run("info \"" + kMrpt + "/localization_demo.rawlog\" --json --out " + dir.string());
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_NE(r.out.find("\"delivered\": 74"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"kind\": \"scan2d\""), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(dir / "info.json"));
  std::stringstream ini;
  ini << std::ifstream(dir / "effective.ini").rdbuf();
  EXPECT_NE(ini.str().find("reorder_window_s = "), std::string::npos);
  EXPECT_NE(ini.str().find("[carmen]"), std::string::npos);
}

TEST(Cli, BadConfigKeyIsAnError) {
  const auto ini = std::filesystem::temp_directory_path() / "slamnav_io_cli_bad.ini";
  std::ofstream(ini) << "[input]\nreorder_windw_s = 1\n";
  const Result r = run("info \"" + kMrpt + "/localization_demo.rawlog\" --config " + ini.string());
  EXPECT_NE(r.rc, 0);
  EXPECT_NE(r.err.find("reorder_windw_s"), std::string::npos) << r.err;
}

TEST(Cli, ConvertRejectsNonRawlogOutput) {
  const Result r = run("convert \"" + kMrpt + "/localization_demo.rawlog\" /tmp/x.txt");
  EXPECT_EQ(r.rc, 2);
  EXPECT_NE(r.err.find(".rawlog"), std::string::npos) << r.err;
}
