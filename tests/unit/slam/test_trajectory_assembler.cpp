#include <gtest/gtest.h>

#include "slamnav/slam/TrajectoryAssembler.h"

using slamnav::common::Pose2;
using slamnav::slam::TrajectoryAssembler;

TEST(TrajectoryAssembler, IdentityCorrectionKeepsFrontEndPoses) {
  TrajectoryAssembler t;
  for (int i = 0; i < 10; ++i) t.addScan(i * 0.1, Pose2(0.2 * i, 0, 0.01 * i), i % 3 == 0);
  std::vector<Pose2> kf;
  for (std::size_t k = 0; k < t.keyframeCount(); ++k) kf.push_back(t.keyframeOdomPose(k));
  const auto out = t.assemble(kf);
  ASSERT_EQ(out.size(), 10u);
  for (int i = 0; i < 10; ++i) {
    EXPECT_NEAR(out[i].pose.x, 0.2 * i, 1e-12);
    EXPECT_NEAR(out[i].pose.yaw, 0.01 * i, 1e-12);
    EXPECT_DOUBLE_EQ(out[i].stamp_s, i * 0.1);
  }
}

TEST(TrajectoryAssembler, KeyframesLandExactlyAndScansBetweenInterpolate) {
  TrajectoryAssembler t;
  for (int i = 0; i <= 4; ++i) t.addScan(i, Pose2(i, 0, 0), i == 0 || i == 4);
  // The optimiser moved the second keyframe 0.4 m sideways.
  const auto out = t.assemble({Pose2(0, 0, 0), Pose2(4, 0.4, 0)});
  EXPECT_NEAR(out[4].pose.y, 0.4, 1e-12);
  EXPECT_NEAR(out[0].pose.y, 0.0, 1e-12);
  EXPECT_NEAR(out[2].pose.y, 0.2, 1e-12);  // half way along the path
  EXPECT_NEAR(out[2].pose.x, 2.0, 1e-12);
}

TEST(TrajectoryAssembler, ScansAfterLastKeyframeFollowItsCorrection) {
  TrajectoryAssembler t;
  t.addScan(0, Pose2(0, 0, 0), true);
  t.addScan(1, Pose2(1, 0, 0), false);
  const auto out = t.assemble({Pose2(0, 0, M_PI / 2)});
  EXPECT_NEAR(out[1].pose.x, 0.0, 1e-12);
  EXPECT_NEAR(out[1].pose.y, 1.0, 1e-12);
}
