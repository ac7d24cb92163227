#include <gtest/gtest.h>

#include "slamnav/common/Pose2.h"

using slamnav::common::Pose2;

TEST(Pose2, ComposeInverseIsIdentity) {
  const Pose2 a(1.0, -2.0, 2.5), b(0.3, 0.7, -3.0);
  const Pose2 i = a * a.inverse();
  EXPECT_NEAR(i.x, 0, 1e-12);
  EXPECT_NEAR(i.y, 0, 1e-12);
  EXPECT_NEAR(i.yaw, 0, 1e-12);
  const Pose2 ab = a * b;
  const Pose2 back = slamnav::common::between(a, ab);
  EXPECT_NEAR(back.x, b.x, 1e-12);
  EXPECT_NEAR(back.y, b.y, 1e-12);
  EXPECT_NEAR(back.yaw, b.yaw, 1e-12);
}

TEST(Pose2, MatrixAgreesWithComposition) {
  const Pose2 a(1.0, 2.0, 0.4), b(-0.5, 0.1, 1.2);
  const Eigen::Matrix3d m = a.matrix() * b.matrix();
  EXPECT_TRUE(m.isApprox((a * b).matrix(), 1e-12));
}

TEST(Pose2, WrapsAndInterpolatesAcrossPi) {
  EXPECT_NEAR(slamnav::common::wrapAngle(3 * M_PI), M_PI, 1e-12);
  const Pose2 m = slamnav::common::interpolate(Pose2(0, 0, 3.0), Pose2(2, 0, -3.0), 0.5);
  EXPECT_NEAR(std::abs(m.yaw), M_PI, 1e-9);
  EXPECT_NEAR(m.x, 1.0, 1e-12);
}
