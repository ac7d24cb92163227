// `slamnav optimize` end to end on the smallest real file, and its typed failures.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "slamnav/backend/GraphFileIo.h"
#include "slamnav/config/Loader.h"
#include "slamnav/backend/OptimizerParams.h"
#include "slamnav/backend/PoseGraphSolver.h"
#include "slamnav/backend/RobustParams.h"

namespace {

struct CliRun {
  int code;
  std::string out;
};

CliRun run(const std::string& args) {
  const std::string cmd = std::string(SLAMNAV_EXE) + " optimize " + args + " 2>&1";
  CliRun r{0, ""};
  FILE* p = popen(cmd.c_str(), "r");
  char buf[4096];
  while (std::fgets(buf, sizeof(buf), p)) r.out += buf;
  r.code = WEXITSTATUS(pclose(p));
  return r;
}

std::string tempDir(const std::string& name) {
  const std::string d = ::testing::TempDir() + "/backend_cli_" + name + "_" + std::to_string(::getpid());
  std::system(("mkdir -p " + d).c_str());
  return d;
}

TEST(OptimizeCli, OptimisesIntelAndWritesOutputs) {
  const std::string dir = tempDir("intel");
  const CliRun r = run("--input " + std::string(SLAMNAV_SHARED_DATASETS) + "/posegraph/intel.g2o.gz --output " + dir +
                    "/out.g2o --config " + SLAMNAV_SOURCE_DIR + "/ini/optimize.ini --json");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("\"vertices\": 1728"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"converged\": true"), std::string::npos) << r.out;
  const auto back = slamnav::backend::loadGraphFile(dir + "/out.g2o");
  EXPECT_NEAR(back.graph.chi2(), 44.42, 0.01);
  EXPECT_TRUE(std::ifstream(dir + "/effective.ini").good());
}

TEST(OptimizeCli, BadInputIsOneLineErrorNamingTheLine) {
  const std::string dir = tempDir("bad");
  std::ofstream(dir + "/bad.g2o") << "VERTEX_SE2 0 0 0 0\nVERTEX_SE2 1 0 0 0\nEDGE_SE2 0 1 1 0 0 1 0 0 1 0 -1\n";
  const CliRun r = run("--input " + dir + "/bad.g2o --output " + dir + "/out.g2o");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.out.find("bad.g2o:3"), std::string::npos) << r.out;
  std::ofstream(dir + "/bad.ini") << "[optimizer]\nmax_iteration = 3\n";
  const CliRun c = run("--input " + dir + "/bad.g2o --output " + dir + "/out.g2o --config " + dir + "/bad.ini");
  EXPECT_EQ(c.code, 1);
  EXPECT_NE(c.out.find("max_iterations"), std::string::npos) << c.out;  // did-you-mean
}

TEST(OptimizeCli, ShippedIniLoadsStrictly) {
  using namespace slamnav;
  config::Loader loader(config::IniFile::load(std::string(SLAMNAV_SOURCE_DIR) + "/ini/optimize.ini"));
  loader.load<backend::GraphReadParams>("input");
  loader.load<backend::InitParams>("initialization");
  loader.load<backend::RobustParams>("robust");
  loader.load<backend::OptimizerParams>("optimizer");
  EXPECT_NO_THROW(loader.finish());
}

}  // namespace
