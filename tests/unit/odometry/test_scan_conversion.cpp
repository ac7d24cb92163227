// The MRPT adapter: aperture, scan direction, validity, NaN and sensor pose.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <mrpt/obs/CObservation2DRangeScan.h>

#include "slamnav/odometry/ScanConversion.h"
#include "slamnav/odometry/ScanPreprocessor.h"

using namespace slamnav;
using namespace slamnav::odometry;

namespace {
mrpt::obs::CObservation2DRangeScan threeBeams() {
  mrpt::obs::CObservation2DRangeScan o;
  o.aperture = float(M_PI);
  o.rightToLeft = true;
  o.resizeScan(3);
  for (std::size_t i = 0; i < 3; ++i) {
    o.setScanRange(i, 2.0f);
    o.setScanRangeValidity(i, true);
  }
  return o;
}
}  // namespace

TEST(ScanConversion, BearingsFollowApertureAndDirectionLikeMrpt) {
  auto o = threeBeams();
  PolarScan s = toPolarScan(o);
  ASSERT_EQ(s.angles_rad.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_NEAR(s.angles_rad[i], o.getScanAngle(i), 1e-6);
  EXPECT_NEAR(s.angles_rad[0], -M_PI / 2, 1e-6);
  o.rightToLeft = false;
  s = toPolarScan(o);
  EXPECT_NEAR(s.angles_rad[0], M_PI / 2, 1e-6);  // clockwise scanner: first beam on the left
  for (std::size_t i = 0; i < 3; ++i) EXPECT_NEAR(s.angles_rad[i], o.getScanAngle(i), 1e-6);
}

TEST(ScanConversion, InvalidAndNonFiniteBeamsAreDropped) {
  auto o = threeBeams();
  o.setScanRangeValidity(0, false);
  o.setScanRange(2, std::numeric_limits<float>::infinity());
  const Points2 pts = scanToPoints(toPolarScan(o), 0.1, 30);
  ASSERT_EQ(pts.size(), 1u);
  EXPECT_NEAR(pts[0].x(), 2.0, 1e-6);
  EXPECT_NEAR(pts[0].y(), 0.0, 1e-6);
}

TEST(ScanConversion, SensorPoseIsAppliedAndAgreesWithMrptPoints) {
  auto o = threeBeams();
  o.sensorPose = mrpt::poses::CPose3D(0.3, -0.1, 0.4, M_PI / 2, 0, 0);  // forward, turned left
  const Points2 pts = scanToPoints(toPolarScan(o), 0.1, 30);
  ASSERT_EQ(pts.size(), 3u);
  EXPECT_NEAR(pts[1].x(), 0.3, 1e-6);  // centre beam looks along base +y
  EXPECT_NEAR(pts[1].y(), 1.9, 1e-6);
  // Upside-down mounting (roll = pi): the bearings mirror in the base frame.
  o.sensorPose = mrpt::poses::CPose3D(0, 0, 0.4, 0, 0, M_PI);
  const Points2 flipped = scanToPoints(toPolarScan(o), 0.1, 30);
  for (std::size_t i = 0; i < 3; ++i) {
    const auto p3 = o.sensorPose.composePoint(
        mrpt::math::TPoint3D(2.0 * std::cos(o.getScanAngle(i)), 2.0 * std::sin(o.getScanAngle(i)), 0));
    EXPECT_NEAR(flipped[i].x(), p3.x, 1e-6);
    EXPECT_NEAR(flipped[i].y(), p3.y, 1e-6);
  }
}
