// Every odometry Params struct loads strictly from its INI section, and the
// effective configuration round-trips.
#include <gtest/gtest.h>

#include "slamnav/config/Loader.h"
#include "slamnav/odometry/CorrelativeMatcher.h"
#include "slamnav/odometry/KeyframeSelector.h"
#include "slamnav/odometry/LidarOdometry.h"
#include "slamnav/odometry/ScanPreprocessor.h"

using namespace slamnav;
using namespace slamnav::odometry;

namespace {
const char* kIni =
    "[preprocess]\nmax_range_m = 25\ndecimation = adaptive\n"
    "[matcher]\nmethod = hybrid\nkernel = huber\nndt_cell_m = 0.75\n"
    "[odometry]\nlocal_map_max_scans = 12\nuse_wheel_prior = false\n"
    "[keyframes]\nspeed_adaptive = true\nmin_distance_m = 1\nmax_distance_m = 5\n"
    "[loop_search]\nlinear_window_m = 3\nangular_window_deg = 40\n";

std::string errorOf(const std::string& text) {
  try {
    config::Loader l(config::IniFile::fromString(text, "slam.ini"));
    l.load<PreprocessParams>("preprocess");
    l.load<MatcherParams>("matcher");
    l.load<OdometryParams>("odometry");
    l.load<KeyframeParams>("keyframes");
    l.load<WideSearchParams>("loop_search");
    l.finish();
  } catch (const common::ConfigError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(OdometryParams, AllSectionsLoadAndRoundTrip) {
  config::Loader l(config::IniFile::fromString(kIni, "slam.ini"));
  const auto pre = l.load<PreprocessParams>("preprocess");
  const auto m = l.load<MatcherParams>("matcher");
  const auto o = l.load<OdometryParams>("odometry");
  const auto k = l.load<KeyframeParams>("keyframes");
  const auto w = l.load<WideSearchParams>("loop_search");
  l.finish();
  EXPECT_EQ(pre.decimation, "adaptive");
  EXPECT_EQ(m.method, "hybrid");
  EXPECT_EQ(m.kernel, "huber");
  EXPECT_EQ(o.local_map_max_scans, 12);
  EXPECT_FALSE(o.use_wheel_prior);
  EXPECT_TRUE(k.speed_adaptive);
  EXPECT_DOUBLE_EQ(w.angular_window_deg, 40);
  EXPECT_NE(makeScanMatcher(m), nullptr);
  const std::string eff = l.effective().toIni();
  EXPECT_EQ(errorOf(eff), "") << eff;
}

TEST(OdometryParams, StrictErrorsNameSectionAndKey) {
  EXPECT_NE(errorOf("[matcher]\nmethod = gicp\n").find("[matcher] method"), std::string::npos);
  EXPECT_NE(errorOf("[matcher]\nmax_iteration = 3\n").find("did you mean 'max_iterations'"), std::string::npos);
  EXPECT_NE(errorOf("[preprocess]\nmin_range_m = 40\n").find("[preprocess] max_range_m"), std::string::npos);
  EXPECT_NE(errorOf("[odometry]\nmin_threshold_m = 3\n").find("[odometry] max_threshold_m"), std::string::npos);
  EXPECT_NE(errorOf("[keyframes]\nspeed_adaptive = true\nmin_distance_m = 9\n").find("[keyframes] max_distance_m"),
            std::string::npos);
}
