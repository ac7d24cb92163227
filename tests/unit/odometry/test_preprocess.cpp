#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "slamnav/odometry/ScanPreprocessor.h"

using namespace slamnav;
using namespace slamnav::odometry;

namespace {
PolarScan fourBeams() {
  PolarScan s;
  s.angles_rad = {-M_PI / 2, 0.0, M_PI / 4, M_PI / 2};
  s.ranges_m = {2.0f, std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity(), 50.0f};
  return s;
}
}  // namespace

TEST(Preprocess, DropsNanInfAndOutOfRange) {
  const Points2 pts = scanToPoints(fourBeams(), 0.1, 30.0);
  ASSERT_EQ(pts.size(), 1u);
  EXPECT_NEAR(pts[0].x(), 0.0, 1e-12);
  EXPECT_NEAR(pts[0].y(), -2.0, 1e-12);
}

TEST(Preprocess, HonoursValidityFlagsAndMinRange) {
  PolarScan s;
  s.angles_rad = {0.0, 0.1, 0.2};
  s.ranges_m = {1.0f, 0.05f, 3.0f};
  s.valid = {1, 1, 0};
  const Points2 pts = scanToPoints(s, 0.1, 30.0);
  ASSERT_EQ(pts.size(), 1u);
  EXPECT_NEAR(pts[0].x(), 1.0, 1e-12);
}

TEST(Preprocess, AppliesLaserPose) {
  PolarScan s;
  s.angles_rad = {0.0};
  s.ranges_m = {2.0f};
  s.T_base_laser = common::Pose2(0.3, 0.1, M_PI / 2);  // looking left, mounted forward
  const Points2 pts = scanToPoints(s, 0.1, 30.0);
  ASSERT_EQ(pts.size(), 1u);
  EXPECT_NEAR(pts[0].x(), 0.3, 1e-9);
  EXPECT_NEAR(pts[0].y(), 2.1, 1e-9);
}

TEST(Preprocess, VoxelKeepsOnePointPerCell) {
  Points2 pts;
  for (int i = 0; i < 100; ++i) pts.emplace_back(0.01 * i, 0.0);  // 1 m line, 1 cm spacing
  const Points2 v = voxelDownsample(pts, 0.1);
  EXPECT_EQ(v.size(), 10u);
  for (std::size_t i = 1; i < v.size(); ++i) EXPECT_GE(v[i].x() - v[i - 1].x(), 0.1 - 1e-9);
  EXPECT_EQ(v.front(), pts.front());  // a real measurement, not an average
}

TEST(Preprocess, AdaptiveVoxelGrowsWhenSparseAndIsClamped) {
  PreprocessParams p;
  EXPECT_NEAR(adaptiveVoxelSize(360, p), p.adaptive_ref_voxel_m, 1e-12);
  EXPECT_NEAR(adaptiveVoxelSize(90, p), 2 * p.adaptive_ref_voxel_m, 1e-12);  // 1/4 the points -> 2x edge
  EXPECT_GT(adaptiveVoxelSize(90, p), adaptiveVoxelSize(1440, p));
  EXPECT_DOUBLE_EQ(adaptiveVoxelSize(1, p), p.adaptive_max_voxel_m);
  EXPECT_DOUBLE_EQ(adaptiveVoxelSize(10000000, p), p.adaptive_min_voxel_m);
  // The seed's 3D rule 0.5 * (N / 1e4)^-0.33 for a 180-beam scan: ~1.9 m, far
  // coarser than an indoor room's structure, which is why we use the 2D rule.
  EXPECT_GT(0.5 * std::pow(180.0 / 1e4, -0.33), 1.5);
}

TEST(Preprocess, EvenBearingsSpanTheFieldOfView) {
  const auto a = evenBearings(181, M_PI);
  EXPECT_NEAR(a.front(), -M_PI / 2, 1e-12);
  EXPECT_NEAR(a.back(), M_PI / 2, 1e-12);
  EXPECT_NEAR(a[90], 0.0, 1e-12);
}

TEST(Preprocess, ParamsValidateRangeOrder) {
  PreprocessParams p;
  p.min_range_m = 5;
  p.max_range_m = 1;
  EXPECT_THROW(p.validate(), config::InvalidParam);
}
