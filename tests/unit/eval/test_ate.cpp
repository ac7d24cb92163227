#include <gtest/gtest.h>

#include <random>

#include "slamnav/eval/AbsoluteTrajectoryError.h"
#include "slamnav/eval/PlanarAlignment.h"

using namespace slamnav;
using common::Pose2;

namespace {
// A loop-like ground-truth path with turns.
eval::Trajectory makeGroundTruth(int n) {
  eval::Trajectory t;
  for (int i = 0; i < n; ++i) {
    const double a = 0.01 * i;
    t.appendPlanar(100.0 + 0.1 * i, Pose2(10 * std::cos(a) + 0.5 * i * 0.01, 6 * std::sin(2 * a), a + 0.3));
  }
  return t;
}

eval::Trajectory transformed(const eval::Trajectory& t, const Pose2& T_est_gt, double stamp_shift = 0) {
  eval::Trajectory out;
  for (const auto& p : t.poses()) out.appendPlanar(p.stamp_s + stamp_shift, T_est_gt * p.planar());
  return out;
}
}  // namespace

TEST(PlanarAlignment, RecoversKnownTransform) {
  const Pose2 T(3.0, -1.0, 2.5);
  std::vector<Eigen::Vector2d> src = {{0, 0}, {1, 0}, {0, 2}, {-3, 1}}, dst;
  for (const auto& p : src) dst.push_back(T * p);
  const auto est = eval::alignPlanar(src, dst);
  ASSERT_TRUE(est);
  EXPECT_NEAR(est->x, 3.0, 1e-9);
  EXPECT_NEAR(est->y, -1.0, 1e-9);
  EXPECT_NEAR(est->yaw, 2.5, 1e-9);
  EXPECT_FALSE(eval::alignPlanar({{1, 1}, {1, 1}}, {{0, 0}, {2, 2}}));
  EXPECT_FALSE(eval::alignPlanar({{1, 1}}, {{0, 0}}));
}

TEST(Ate, RigidlyMovedGroundTruthAlignsBackToZero) {
  const auto gt = makeGroundTruth(600);
  const auto est = transformed(gt, Pose2(-40.0, 12.0, -2.9), 0.004);  // stamps off by 4 ms
  const auto r = eval::computeAte(est, gt, {});
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.pairs.size(), 600u);
  EXPECT_LT(r.translation_m.rmse, 1e-9);
  EXPECT_LT(r.rotation_deg.max, 1e-7);
  // T_gt_est undoes the motion.
  const Pose2 back = r.T_gt_est * Pose2(-40.0, 12.0, -2.9);
  EXPECT_NEAR(back.x, 0, 1e-9);
  EXPECT_NEAR(back.y, 0, 1e-9);
  EXPECT_NEAR(back.yaw, 0, 1e-9);
}

TEST(Ate, IsotropicNoiseGivesExpectedRmse) {
  const auto gt = makeGroundTruth(4000);
  std::mt19937 rng(7);
  const double sigma = 0.05;  // per axis
  std::normal_distribution<double> n(0.0, sigma);
  eval::Trajectory est;
  for (const auto& p : gt.poses()) {
    const Pose2 g = p.planar();
    est.appendPlanar(p.stamp_s, Pose2(3 + g.x + n(rng), -2 + g.y + n(rng), g.yaw));
  }
  const auto r = eval::computeAte(est, gt, {});
  ASSERT_TRUE(r.ok());
  // E|e|^2 = 2 sigma^2 for 2D isotropic noise.
  EXPECT_NEAR(r.translation_m.rmse, sigma * std::sqrt(2.0), 0.03 * sigma * std::sqrt(2.0));
}

TEST(Ate, AssociationRespectsToleranceAndCounts) {
  const auto gt = makeGroundTruth(100);
  eval::Trajectory est;
  for (std::size_t i = 0; i < gt.size(); i += 2) est.append(gt[i]);  // every other pose
  eval::Trajectory far = transformed(gt, Pose2(), 0.05);            // 50 ms late
  eval::AteParams p;
  p.max_dt_s = 0.02;
  const auto r = eval::computeAte(est, gt, p);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.pairs.size(), 50u);
  EXPECT_EQ(r.est_poses, 50u);
  EXPECT_EQ(r.gt_poses, 100u);
  const auto none = eval::computeAte(far, gt, p);
  EXPECT_EQ(none.status, eval::AteStatus::TooFewAssociations);
  EXPECT_TRUE(none.pairs.empty());
}

TEST(Ate, OneToOneAssociation) {
  eval::Trajectory gt, est;
  gt.appendPlanar(1.00, Pose2(0, 0, 0));
  gt.appendPlanar(1.01, Pose2(1, 0, 0));
  gt.appendPlanar(2.00, Pose2(2, 1, 0));
  est.appendPlanar(1.004, Pose2(0, 0, 0));  // nearest for both gt 0 and gt 1
  est.appendPlanar(2.00, Pose2(2, 1, 0));
  const auto pairs = eval::associateByStamp(est, gt, 0.02);
  ASSERT_EQ(pairs.size(), 2u);
  EXPECT_EQ(pairs[0].gt, 0u);  // the closer one wins
  EXPECT_EQ(pairs[1].gt, 2u);
}

namespace {
// A 3D helix with changing attitude (like a handheld or legged trajectory).
eval::Trajectory helix(int n) {
  eval::Trajectory t;
  for (int i = 0; i < n; ++i) {
    const double a = 0.05 * i;
    eval::StampedPose p;
    p.stamp_s = i * 0.1;
    p.t_world_body = {3 * std::cos(a), 3 * std::sin(a), 0.2 * a};
    p.q_world_body = Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(0.3 * std::sin(a), Eigen::Vector3d::UnitX());
    t.append(p);
  }
  return t;
}

eval::Trajectory similarity(const eval::Trajectory& t, const Eigen::Quaterniond& q, const Eigen::Vector3d& d, double s) {
  eval::Trajectory out;
  for (auto p : t.poses()) {
    p.t_world_body = s * (q * p.t_world_body) + d;
    p.q_world_body = q * p.q_world_body;
    out.append(p);
  }
  return out;
}
}  // namespace

TEST(Ate, Se3AndSim3AlignmentsRecoverKnownTransforms) {
  const auto gt = helix(300);
  const Eigen::Quaterniond q(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()));
  const Eigen::Vector3d d(4, -2, 1);
  eval::AteParams p;
  p.alignment = eval::Alignment::Se3;
  const auto rigid = eval::computeAte(similarity(gt, q, d, 1.0), gt, p);
  ASSERT_TRUE(rigid.ok());
  EXPECT_LT(rigid.translation_m.max, 1e-9);
  EXPECT_LT(rigid.rotation_deg.max, 1e-6);
  EXPECT_NEAR(rigid.scale, 1.0, 1e-12);

  const auto scaled = similarity(gt, q, d, 2.5);
  EXPECT_GT(eval::computeAte(scaled, gt, p).translation_m.rmse, 1.0);  // SE(3) cannot undo a scale
  p.alignment = eval::Alignment::Sim3;
  const auto sim = eval::computeAte(scaled, gt, p);
  EXPECT_LT(sim.translation_m.max, 1e-9);
  EXPECT_NEAR(sim.scale, 1 / 2.5, 1e-12);

  // A planar alignment cannot undo a tilt; "none" does not align at all.
  p.alignment = eval::Alignment::Planar;
  EXPECT_GT(eval::computeAte(similarity(gt, q, d, 1.0), gt, p).translation_m.rmse, 0.5);
  p.alignment = eval::Alignment::None;
  EXPECT_LT(eval::computeAte(gt, gt, p).translation_m.max, 1e-12);
  EXPECT_NEAR(eval::computeAte(similarity(gt, Eigen::Quaterniond::Identity(), d, 1.0), gt, p).translation_m.rmse,
              d.norm(), 1e-9);
}
