#include <gtest/gtest.h>

#include "slamnav/config/Loader.h"
#include "slamnav/navigation/NavigatorParams.h"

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
