// A degenerate loop match accepted for its observable directions only: its
// information along the degenerate direction (a corridor's axis) is removed.
#include <gtest/gtest.h>

#include "slamnav/slam/LoopClosure.h"

using namespace slamnav;

TEST(LoopClosure, ProjectOutDegenerateRemovesOnlyTheCorridorAxis) {
  // A corridor along x: strong across it (y) and in yaw, weak (noise-tilted normals) along it.
  Eigen::Matrix3d info;
  info << 40.0, 5.0, 2.0,  //
      5.0, 1e4, 300.0,     //
      2.0, 300.0, 5e4;
  Eigen::Matrix3d basis = Eigen::Matrix3d::Zero();
  basis.col(0) = Eigen::Vector3d::UnitX();
  const Eigen::Matrix3d p = slam::projectOutDegenerate(info, basis, 1, 4.0);
  EXPECT_NEAR(p.row(0).norm(), 0.0, 1e-12);
  EXPECT_NEAR(p.col(0).norm(), 0.0, 1e-12);
  EXPECT_NEAR(p(1, 1), 1e4, 1e-9);
  EXPECT_NEAR(p(2, 2), 5e4, 1e-9);
  EXPECT_NEAR(p(1, 2), 300.0, 1e-9);
  // A rotation direction in the matcher's scaled coordinates (yaw * length): removed in yaw.
  Eigen::Matrix3d rot = Eigen::Matrix3d::Zero();
  rot.col(0) = Eigen::Vector3d::UnitZ();
  const Eigen::Matrix3d q = slam::projectOutDegenerate(info, rot, 1, 4.0);
  EXPECT_NEAR(q.row(2).norm(), 0.0, 1e-12);
  EXPECT_NEAR(q(0, 0), 40.0, 1e-9);
  // No degenerate direction: unchanged.
  EXPECT_TRUE(slam::projectOutDegenerate(info, basis, 0, 4.0).isApprox(info));
}
