// `slamnav eval` end to end: exit codes, JSON, the plot and error messages.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

namespace {
const std::string kGt = std::string(SLAMNAV_SHARED_DATASETS) + "/carmen/aces.gt.tum";

struct Run {
  int status;
  std::string out;
};

Run run(const std::string& args) {
  const std::string cmd = std::string(SLAMNAV_EXE) + " eval " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  Run r{-1, ""};
  char buf[4096];
  while (std::fgets(buf, sizeof buf, p)) r.out += buf;
  const int st = pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

std::string tempDir(const std::string& name) {
  const auto d = std::filesystem::temp_directory_path() / name;
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d.string();
}
}  // namespace

TEST(EvalCli, GroundTruthAgainstItselfWritesJsonPlotAndEffectiveConfig) {
  const std::string dir = tempDir("slamnav_eval_cli");
  const auto r = run("--est " + kGt + " --gt " + kGt + " --json --align se3 --plot " + dir + "/plot.png --out " + dir);
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("\"associated\": 440"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"rmse\": 0,"), std::string::npos) << r.out;
  const cv::Mat img = cv::imread(dir + "/plot.png");
  EXPECT_FALSE(img.empty());
  EXPECT_GT(img.cols, 500);
  EXPECT_TRUE(std::filesystem::exists(dir + "/eval.json"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/ate_errors.txt"));
  std::ifstream eff(dir + "/effective.ini");
  std::string text((std::istreambuf_iterator<char>(eff)), {});
  EXPECT_NE(text.find("max_stamp_diff_s"), std::string::npos) << text;
  EXPECT_NE(text.find("alignment = se3"), std::string::npos) << text;
  EXPECT_NE(r.out.find("\"alignment\": \"se3\""), std::string::npos) << r.out;
}

TEST(EvalCli, BadInputsFailWithOneClearLine) {
  const std::string dir = tempDir("slamnav_eval_cli_bad");
  {
    std::ofstream(dir + "/bad.tum") << "1 0 0 0 0 0 0 1\n2 0 0 0 0 0 1\n";
    std::ofstream(dir + "/bad.ini") << "[eval]\nmax_stamp_dif_s = 0.1\n";
  }
  auto r = run("--est " + dir + "/bad.tum --gt " + kGt);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("bad.tum: line 2: expected 8 numbers"), std::string::npos) << r.out;
  r = run("--est " + kGt + " --gt " + kGt + " --config " + dir + "/bad.ini");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("did you mean 'max_stamp_diff_s'"), std::string::npos) << r.out;
  r = run("--est " + kGt);
  EXPECT_EQ(r.status, 2) << r.out;
  r = run("--est " + kGt + " --gt " + kGt + " --est-format csv");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("unknown trajectory format 'csv'"), std::string::npos) << r.out;
  // Disjoint stamps: ATE fails with a reason, non-zero exit.
  r = run("--est " + kGt + " --gt " + std::string(SLAMNAV_SHARED_DATASETS) + "/radish/aces.gt.tum");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("too few associated poses"), std::string::npos) << r.out;
  // ... while the relations are still reported.
  r = run("--est " + std::string(SLAMNAV_SHARED_DATASETS) + "/radish/aces.gt.tum --gt " + kGt + " --relations " +
          std::string(SLAMNAV_SHARED_DATASETS) + "/radish/aces.relations");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("relations translational error"), std::string::npos) << r.out;
}

TEST(EvalCli, RelationsOnlyReportsUsedAndMissed) {
  const std::string dir = tempDir("slamnav_eval_cli_rel");
  const std::string radish = std::string(SLAMNAV_SHARED_DATASETS) + "/radish/";
  const auto r = run("--est " + radish + "aces.gt.tum --relations " + radish + "aces.relations --out " + dir);
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("of 1279 used"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("relations translational error: 0.0"), std::string::npos) << r.out;
  // A folder stands for its trajectory.tum (what slamnav map writes).
  const std::string run_dir = tempDir("slamnav_eval_cli_run");
  std::filesystem::copy_file(radish + "aces.gt.tum", run_dir + "/trajectory.tum");
  EXPECT_EQ(run("--est " + run_dir + " --gt " + radish + "aces.gt.tum").status, 0);
  std::ifstream errors(dir + "/relation_errors.txt");
  std::string header;
  std::getline(errors, header);
  EXPECT_EQ(header, "# stamp1 stamp2 translation_error_m rotation_error_deg");
}
