#include <gtest/gtest.h>

#include <cmath>

#include "slamnav/io/CarmenGeometry.h"

using namespace slamnav::io;

namespace {
constexpr double kDeg = M_PI / 180.0;

CarmenLaser laser(const std::string& type, std::size_t n) {
  CarmenLaser l;
  l.type = type;
  l.ranges.assign(n, 1.0f);
  return l;
}

/// Ray i as MRPT draws it (symmetric about the scan frame) in the laser mount frame.
double mrptRayInMount(const CarmenScanGeometry& g, std::size_t i, std::size_t n) {
  const double in_scan = -0.5 * g.aperture_rad + g.aperture_rad * static_cast<double>(i) / static_cast<double>(n - 1);
  return in_scan + (g.T_base_scan.yaw - g.T_base_laser.yaw);
}
}  // namespace

TEST(CarmenGeometry, OneEightyBeamsSpanMinus90ToPlus89LikeCarmen) {
  const auto g = carmenScanGeometry(laser("FLASER", 180), CarmenParams{}, {});
  EXPECT_NEAR(g.resolution_rad, 1.0 * kDeg, 1e-12);
  EXPECT_NEAR(g.aperture_rad, 179.0 * kDeg, 1e-12);
  EXPECT_NEAR(g.T_base_scan.yaw, -0.5 * kDeg, 1e-12);
  for (std::size_t i : {0u, 1u, 90u, 179u}) EXPECT_NEAR(mrptRayInMount(g, i, 180), (-90.0 + i) * kDeg, 1e-9) << i;
  EXPECT_DOUBLE_EQ(g.max_range_m, 80.0);
}

TEST(CarmenGeometry, ThreeSixtyOneBeamsAreSymmetric) {
  const auto g = carmenScanGeometry(laser("FLASER", 361), CarmenParams{}, {});
  EXPECT_NEAR(g.aperture_rad, M_PI, 1e-12);
  EXPECT_NEAR(g.T_base_scan.yaw, 0.0, 1e-12);
}

TEST(CarmenGeometry, LogParamsSetResolutionRangeAndMount) {
  const std::map<std::string, std::string> params = {{"laser_front_laser_resolution", "0.5"},
                                                     {"robot_front_laser_max", "50.0"},
                                                     {"robot_frontlaser_offset", "0.25"}};
  const auto g = carmenScanGeometry(laser("FLASER", 360), CarmenParams{}, params);
  EXPECT_NEAR(g.aperture_rad, 179.5 * kDeg, 1e-12);
  EXPECT_NEAR(g.T_base_scan.yaw, -0.25 * kDeg, 1e-12);
  EXPECT_DOUBLE_EQ(g.max_range_m, 50.0);
  EXPECT_DOUBLE_EQ(g.T_base_laser.x, 0.25);
}

TEST(CarmenGeometry, IniOverridesBeatTheLog) {
  CarmenParams p;
  p.resolution_deg = 0.25;
  p.max_range_m = 30;
  const auto g = carmenScanGeometry(laser("FLASER", 181), p, {{"laser_front_laser_resolution", "1.0"}});
  EXPECT_NEAR(g.aperture_rad, 45.0 * kDeg, 1e-12);
  EXPECT_DOUBLE_EQ(g.max_range_m, 30.0);
}

TEST(CarmenGeometry, RearLaserLooksBackwards) {
  const auto g = carmenScanGeometry(laser("RLASER", 181), CarmenParams{}, {{"robot_rearlaser_offset", "-0.3"}});
  EXPECT_DOUBLE_EQ(g.T_base_laser.x, -0.3);
  EXPECT_NEAR(std::abs(g.T_base_laser.yaw), M_PI, 1e-12);
}

TEST(CarmenGeometry, RobotLaserUsesItsOwnStartAndResolution) {
  CarmenLaser l = laser("ROBOTLASER1", 201);
  l.start_angle_rad = -1.0;
  l.resolution_rad = 0.01;
  l.max_range_m = 20.0;
  const auto g = carmenScanGeometry(l, CarmenParams{}, {});
  EXPECT_NEAR(g.aperture_rad, 2.0, 1e-12);
  EXPECT_NEAR(g.T_base_scan.yaw, 0.0, 1e-12);
  EXPECT_NEAR(mrptRayInMount(g, 0, 201), -1.0, 1e-9);
  EXPECT_DOUBLE_EQ(g.max_range_m, 20.0);
}
