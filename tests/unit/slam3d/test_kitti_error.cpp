// The KITTI relative translational error: a 1 % scale error reads 1 %; a
// rigidly moved copy of the ground truth reads 0 (no alignment needed).
#include <gtest/gtest.h>

#include <cmath>

#include "slamnav/eval/KittiRelativeError.h"

using namespace slamnav::eval;

namespace {
Trajectory circle(double scale, const Eigen::Isometry3d& T = Eigen::Isometry3d::Identity()) {
  Trajectory t;
  for (int i = 0; i < 3000; ++i) {  // 0.5 m apart: 1500 m along a gentle 10 km radius arc
    const double a = i * 0.5e-4;
    Eigen::Isometry3d P = Eigen::Isometry3d::Identity();
    P.translation() = scale * Eigen::Vector3d(1e4 * std::sin(a), 1e4 * (1 - std::cos(a)), 0.0);
    P.linear() = Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    P = T * P;
    StampedPose s;
    s.stamp_s = i * 0.1;
    s.t_world_body = P.translation();
    s.q_world_body = Eigen::Quaterniond(P.linear());
    t.append(s);
  }
  return t;
}
}  // namespace

TEST(KittiRelativeError, ScaleErrorReadsAsPercent) {
  const KittiResult r = computeKittiError(circle(1.01), circle(1.0));
  ASSERT_EQ(r.per_length.size(), 8u);
  EXPECT_NEAR(r.translation_pct, 1.0, 0.01);
  EXPECT_NEAR(r.rotation_deg_per_m, 0.0, 1e-6);
  EXPECT_EQ(r.associated, 3000u);
}

TEST(KittiRelativeError, InvariantToARigidMotionAndEmptyWhenShort) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(0.2, 0.1, 1).normalized()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(5, -3, 2);
  EXPECT_NEAR(computeKittiError(circle(1.0, T), circle(1.0)).translation_pct, 0.0, 1e-6);
  KittiParams p;
  p.lengths_m = {5000};
  EXPECT_EQ(computeKittiError(circle(1.0), circle(1.0), p).segments, 0u);
}
