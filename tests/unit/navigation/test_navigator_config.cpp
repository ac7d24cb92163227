#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>

#include "slamnav/config/Loader.h"
#include "slamnav/navigation/NavigatorParams.h"
#include "slamnav/navigation/ShippedConfig.h"

using namespace slamnav;

TEST(NavigatorConfig, ShippedConfigLoadsStrictly) {
  config::Loader l(config::IniFile::load(std::string(SLAMNAV_SOURCE_DIR) + "/ini/navigate.ini"));
  const auto c = navigation::loadNavigatorConfig(l);
  const navigation::NavigatorConfig d;
  EXPECT_EQ(c.navigator.local_window_m, d.navigator.local_window_m);
  EXPECT_EQ(c.dwa.sim_time_s, 2.0);  // shipped 2 s, component default 3 s (see the ini)
  EXPECT_EQ(c.localizer.lost_after_scans, d.localizer.lost_after_scans);
  EXPECT_EQ(c.critics.critics, d.critics.critics);
}

TEST(NavigatorConfig, UnknownKeyAndSectionAreErrors) {
  config::Loader a(config::IniFile::fromString("[navigator]\nlocal_windw_m = 3\n", "bad.ini"));
  EXPECT_THROW(navigation::loadNavigatorConfig(a), common::ConfigError);
  config::Loader b(config::IniFile::fromString("[navigatr]\nlocal_window_m = 3\n", "bad.ini"));
  EXPECT_THROW(navigation::loadNavigatorConfig(b), common::ConfigError);
  config::Loader c(config::IniFile::fromString("[dwa]\nmin_v_mps = 2\nmax_v_mps = 1\n", "bad.ini"));
  EXPECT_THROW(navigation::loadNavigatorConfig(c), common::ConfigError);
}

namespace {
std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}
}  // namespace

// `slamnav navigate` without --config runs the compiled-in ini/navigate.ini:
// the text is the file's, and every key loads to the same effective value.
TEST(NavigatorConfig, BuiltInDefaultsAreTheShippedIni) {
  const std::string path = std::string(SLAMNAV_SOURCE_DIR) + "/ini/navigate.ini";
  EXPECT_EQ(navigation::shippedNavigateIni(), slurp(path)) << "rebuild: the compiled-in copy is stale";
  config::Loader from_file(config::IniFile::load(path));
  navigation::loadNavigatorConfig(from_file);
  config::Loader built_in(
      config::IniFile::fromString(navigation::shippedNavigateIni(), navigation::kShippedNavigateIniName));
  const auto c = navigation::loadNavigatorConfig(built_in);
  EXPECT_EQ(built_in.effective().toIni(), from_file.effective().toIni());
  // And it is not the component defaults (which keep the seed's numbers).
  EXPECT_EQ(c.dwa.sim_time_s, 2.0);
  EXPECT_NE(c.dwa.sim_time_s, control::DwaParams{}.sim_time_s);
}

// The CLI itself: a run without --config writes the same effective.ini as one with the shipped file.
TEST(NavigatorConfig, NavigateWithoutConfigRunsTheShippedValues) {
  const std::string tmp = std::getenv("TMPDIR") ? std::getenv("TMPDIR") : "/tmp";
  const std::string scenario = std::string(SLAMNAV_SOURCE_DIR) + "/scenarios/start_near_wall.ini";
  const std::string a = tmp + "/nav_no_config", b = tmp + "/nav_with_config";
  const std::string cmd = std::string(SLAMNAV_EXE) + " navigate --scenario " + scenario + " --out ";
  ASSERT_EQ(std::system((cmd + a + " > /dev/null").c_str()), 0);
  ASSERT_EQ(std::system((cmd + b + " --config " + SLAMNAV_SOURCE_DIR + "/ini/navigate.ini > /dev/null").c_str()), 0);
  const std::string ea = slurp(a + "/effective.ini"), eb = slurp(b + "/effective.ini");
  ASSERT_FALSE(ea.empty());
  EXPECT_EQ(ea, eb);
  EXPECT_EQ(slurp(a + "/metrics.json").substr(0, 200), slurp(b + "/metrics.json").substr(0, 200));
}
