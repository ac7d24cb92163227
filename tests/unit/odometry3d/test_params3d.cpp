// The 3D front end's Params load strictly from their sections
// ([preprocess3d], [matcher3d], [local_map3d], [odometry3d]) and validate.
#include <gtest/gtest.h>

#include "slamnav/common/Error.h"
#include "slamnav/config/Loader.h"
#include "slamnav/odometry3d/LidarOdometry3D.h"
#include "slamnav/odometry3d/Preprocess3D.h"

using namespace slamnav;
using namespace slamnav::odometry3d;

namespace {
std::string errorOf(const std::string& text) {
  try {
    config::Loader l(config::IniFile::fromString(text, "lio.ini"));
    l.load<Preprocess3DParams>("preprocess3d");
    l.load<Matcher3DParams>("matcher3d");
    l.load<LocalMap3DParams>("local_map3d");
    l.load<LidarOdometry3DParams>("odometry3d");
    l.finish();
  } catch (const common::ConfigError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(Odometry3DParams, SectionsLoad) {
  config::Loader l(config::IniFile::fromString(
      "[preprocess3d]\nvoxel = fixed\nvoxel_m = 0.4\nground = thin\nfeatures = loam\nfeature_max_edges_per_sweep = 150\n"
      "[matcher3d]\nmethod = hybrid\nkernel = huber\n"
      "[local_map3d]\nvoxel_m = 0.8\nradius_m = 40\nmax_points = 100000\n"
      "[odometry3d]\nmax_threshold_m = 2.5\n",
      "lio.ini"));
  const auto pre = l.load<Preprocess3DParams>("preprocess3d");
  const auto m = l.load<Matcher3DParams>("matcher3d");
  const auto lm = l.load<LocalMap3DParams>("local_map3d");
  const auto o = l.load<LidarOdometry3DParams>("odometry3d");
  l.finish();
  EXPECT_EQ(pre.voxel, "fixed");
  EXPECT_DOUBLE_EQ(pre.voxel_m, 0.4);
  EXPECT_EQ(pre.feature_params.max_edges_per_sweep, 150);
  EXPECT_EQ(m.method, "hybrid");
  EXPECT_DOUBLE_EQ(lm.target.voxel_m, 0.8);
  EXPECT_EQ(lm.max_points, 100000u);
  EXPECT_DOUBLE_EQ(o.max_threshold_m, 2.5);
}

TEST(Odometry3DParams, BadValuesNameTheKey) {
  EXPECT_NE(errorOf("[matcher3d]\nmethod = gicp\n").find("method"), std::string::npos);
  EXPECT_NE(errorOf("[preprocess3d]\nvoxel_size_m = 0.3\n").find("voxel_size_m"), std::string::npos);  // unknown key
  EXPECT_NE(errorOf("[preprocess3d]\nmin_range_m = 50\nmax_range_m = 10\n").find("max_range_m"), std::string::npos);
  EXPECT_NE(errorOf("[local_map3d]\nvoxel_m = -1\n").find("voxel_m"), std::string::npos);
  EXPECT_NE(errorOf("[odometry3d]\nmin_threshold_m = 2\nmax_threshold_m = 1\n").find("max_threshold_m"),
            std::string::npos);
  EXPECT_NE(errorOf("[local_map3d]\nmax_points_per_voxel = 10\nthin_points_per_voxel = 12\n").find("thin_points_per_voxel"),
            std::string::npos);
  EXPECT_NE(errorOf("[odometry3d]\nguess_search_when = sometimes\n").find("guess_search_when"), std::string::npos);
  EXPECT_NE(errorOf("[odometry3d]\nguess_yaw_step_deg = 0\n").find("guess_yaw_step_deg"), std::string::npos);
  EXPECT_EQ(errorOf("[odometry3d]\nguess_search_when = after_trouble\nguess_yaw_window_deg = 9\n"), "");
  EXPECT_EQ(errorOf("[matcher3d]\nmethod = ndt\n"), "");
}
