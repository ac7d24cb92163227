#include <gtest/gtest.h>

#include "slamnav/eval/RelativePoseError.h"

using namespace slamnav;
using common::Pose2;

TEST(Rpe, ConstantPerStepBiasIsRecovered) {
  // Ground truth drives straight 0.1 m per step; the estimate drives 0.11 m and
  // turns 0.5 deg more per step.
  eval::Trajectory gt, est;
  Pose2 e;
  for (int i = 0; i < 200; ++i) {
    gt.appendPlanar(i, Pose2(0.1 * i, 0, 0));
    est.appendPlanar(i, e);
    e = e * Pose2(0.11, 0, 0.5 * M_PI / 180);
  }
  std::vector<eval::AssociatedPair> pairs;
  for (std::size_t i = 0; i < 200; ++i) pairs.push_back({i, i});
  eval::RpeParams p;
  p.steps = {1, 10};
  p.distances_m = {0.95, 50.0};
  const auto r = eval::computeRpe(est, gt, pairs, p);
  ASSERT_EQ(r.size(), 4u);
  EXPECT_EQ(r[0].translation_m.count, 199u);
  EXPECT_NEAR(r[0].translation_m.rmse, 0.01, 1e-9);
  EXPECT_NEAR(r[0].rotation_deg.rmse, 0.5, 1e-9);
  EXPECT_EQ(r[1].translation_m.count, 190u);
  EXPECT_NEAR(r[1].rotation_deg.mean, 5.0, 1e-9);
  EXPECT_EQ(r[1].label(), "10 steps");
  // 0.95 m of ground truth: reached after 10 steps.
  EXPECT_EQ(r[2].translation_m.count, 190u);
  EXPECT_NEAR(r[2].rotation_deg.mean, 5.0, 1e-6);
  EXPECT_EQ(r[2].label(), "0.95 m");
  // Drift per travelled distance: each pair spans exactly 1.0 m of ground truth.
  EXPECT_NEAR(r[2].translation_pct.mean, 100 * r[2].translation_m.mean / 1.0, 1e-6);
  EXPECT_GT(r[2].translation_pct.mean, 9.0);
  EXPECT_EQ(r[3].translation_m.count, 0u);  // the path is only 19.9 m long
}

TEST(Rpe, PerfectEstimateHasZeroError) {
  eval::Trajectory gt;
  for (int i = 0; i < 50; ++i) gt.appendPlanar(i, Pose2(std::cos(0.1 * i), std::sin(0.1 * i), 0.1 * i + 1.57));
  std::vector<eval::AssociatedPair> pairs;
  for (std::size_t i = 0; i < 50; ++i) pairs.push_back({i, i});
  for (const auto& r : eval::computeRpe(gt, gt, pairs, {})) EXPECT_LT(r.translation_m.max, 1e-12) << r.label();
}

TEST(Rpe, SpatialMotionErrorIncludesRollAndPitch) {
  // Same positions, but the estimate rolls 1 deg more per step.
  eval::Trajectory gt, est;
  for (int i = 0; i < 20; ++i) {
    eval::StampedPose g;
    g.stamp_s = i;
    g.t_world_body = {0.1 * i, 0, 0};
    gt.append(g);
    eval::StampedPose e = g;
    e.q_world_body = Eigen::Quaterniond(Eigen::AngleAxisd(i * M_PI / 180, Eigen::Vector3d::UnitX()));
    est.append(e);
  }
  std::vector<eval::AssociatedPair> pairs;
  for (std::size_t i = 0; i < 20; ++i) pairs.push_back({i, i});
  eval::RpeParams p;
  p.steps = {1, 5};
  p.distances_m = {};
  const auto r = eval::computeRpe(est, gt, pairs, p);
  EXPECT_NEAR(r[0].rotation_deg.mean, 1.0, 1e-9);
  EXPECT_NEAR(r[1].rotation_deg.mean, 5.0, 1e-9);
}
