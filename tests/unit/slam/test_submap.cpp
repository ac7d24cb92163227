// Loop-verification submaps: the points of keyframes [centre - w, centre + w]
// in the centre keyframe's frame (each keyframe's points moved by
// T_centre_map * T_map_kf, one rotation per keyframe), the window clipped at
// both ends of the keyframe list.
#include <gtest/gtest.h>

#include <cmath>

#include "slamnav/slam/LoopClosure.h"

using namespace slamnav;
using namespace slamnav::slam;
using common::Pose2;
using odometry::Points2;

TEST(Submap, WindowIsClippedAtBothEnds) {
  EXPECT_EQ(submapWindow(0, 3, 10), (std::pair<std::size_t, std::size_t>(0, 3)));
  EXPECT_EQ(submapWindow(5, 3, 10), (std::pair<std::size_t, std::size_t>(2, 8)));
  EXPECT_EQ(submapWindow(9, 3, 10), (std::pair<std::size_t, std::size_t>(6, 9)));
}

TEST(Submap, PointsAreInTheCentreFrame) {
  // Three keyframes, one point each far apart (no two share a voxel).
  const std::vector<Pose2> T_map_kf = {Pose2(1.0, 2.0, 0.3), Pose2(4.0, -1.0, -1.2), Pose2(-3.0, 0.5, 2.9)};
  const std::vector<Points2> pts = {{Eigen::Vector2d(1.0, 0.0)}, {Eigen::Vector2d(0.5, 2.0)},
                                    {Eigen::Vector2d(-2.0, 1.0)}};
  const Points2 sub = buildSubmap(pts, T_map_kf, 1, 1, 0.01);
  ASSERT_EQ(sub.size(), 3u);
  const Pose2 T_c_map = T_map_kf[1].inverse();
  for (std::size_t j = 0; j < 3; ++j) {
    const Eigen::Vector2d expected = (T_c_map * T_map_kf[j]) * pts[j][0];
    bool found = false;
    for (const auto& q : sub) found = found || (q - expected).norm() < 1e-12;  // voxels keep their first point as it is
    EXPECT_TRUE(found) << "keyframe " << j << " expected at " << expected.transpose();
  }
  // The centre keyframe's own point stays where it is in its frame.
  const Points2 own = buildSubmap(pts, T_map_kf, 1, 0, 0.01);
  ASSERT_EQ(own.size(), 1u);
  EXPECT_LT((own[0] - pts[1][0]).norm(), 1e-12);
}
