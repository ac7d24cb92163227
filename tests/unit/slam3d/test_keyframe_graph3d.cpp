// The SE(3) keyframe graph: GNSS factors pull odometry drift back; the ENU ->
// map alignment recovers a known yaw + translation; a wrong fix is gated.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>

#include "slamnav/slam3d/GnssAlignment.h"
#include "slamnav/slam3d/KeyframeGraph3D.h"

using namespace slamnav;
using namespace slamnav::slam3d;

namespace {
Eigen::Isometry3d truePose(int k) {  // a 1 m step along a gentle curve
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  const double yaw = 0.02 * k;
  T.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(50 * std::sin(yaw), 50 * (1 - std::cos(yaw)), 0.0);
  return T;
}

/// Odometry with a scale and a heading drift (what a lidar odometry in a corridor does).
Eigen::Isometry3d driftingStep(int k) {
  Eigen::Isometry3d d = truePose(k - 1).inverse() * truePose(k);
  d.translation() *= 1.03;
  d.linear() = d.linear() * Eigen::AngleAxisd(0.004, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return d;
}

double maxError(const KeyframeGraph3D& g, int n) {
  double e = 0;
  for (int k = 0; k < n; ++k) e = std::max(e, (g.pose(std::size_t(k)).translation() - truePose(k).translation()).norm());
  return e;
}

std::unique_ptr<KeyframeGraph3D> build(int n, bool gnss) {
  auto gp = std::make_unique<KeyframeGraph3D>(KeyframeGraph3DParams{});
  KeyframeGraph3D& g = *gp;
  const Matrix6d info = Matrix6d::Identity() * 1e3;  // 3 cm, 1.8 deg: the size of the drift per step
  Eigen::Isometry3d guess = truePose(0);
  const Eigen::Vector3d lever(0.5, 0.0, 1.5);
  for (int k = 0; k < n; ++k) {
    const Eigen::Isometry3d step = k == 0 ? Eigen::Isometry3d::Identity() : driftingStep(k);
    guess = k == 0 ? guess : guess * step;
    g.addKeyframe(k, guess, step, info, std::nullopt, Eigen::Vector3d::Zero());
    if (gnss && k % 5 == 0)  // the antenna, at the lever arm, measured with 0.2 m noise-free fixes
      g.addGnss(std::size_t(k), truePose(k) * lever, Eigen::Matrix3d::Identity() / 0.04, lever,
                backend::makeRobustKernel("huber", 2.0));
    g.update();
  }
  g.finalSolve(backend::OptimizerParams{});
  return gp;
}
}  // namespace

TEST(KeyframeGraph3D, GnssFactorsPullDriftBack) {
  constexpr int n = 80;
  const auto odo_only = build(n, false);
  const auto with_gnss = build(n, true);
  const double e_odo = maxError(*odo_only, n), e_gnss = maxError(*with_gnss, n);
  std::printf("max error: odometry only %.3f m, with GNSS %.3f m\n", e_odo, e_gnss);
  EXPECT_GT(e_odo, 5.0);   // 3 % scale + heading drift over 80 m
  // The fixes (every 5 m, 0.2 m) hold the trajectory: what is left is the compromise with 80
  // consistently biased odometry edges (the heading of the anchored first pose is kept).
  EXPECT_LT(e_gnss, 1.0);
  EXPECT_LT(e_gnss, 0.1 * e_odo);
  EXPECT_EQ(with_gnss->counts().gnss, 16u);
}

TEST(KeyframeGraph3D, ImuVariablesStayRegularWithoutImuFactors) {
  KeyframeGraph3DParams p;
  p.imu_factors = true;  // velocity + bias variables, but every interval lacks IMU (a gap)
  KeyframeGraph3D g(p);
  for (int k = 0; k < 5; ++k) {
    const Eigen::Isometry3d step = k == 0 ? Eigen::Isometry3d::Identity() : truePose(k - 1).inverse() * truePose(k);
    g.addKeyframe(k, truePose(k), step, Matrix6d::Identity() * 1e4, std::nullopt, Eigen::Vector3d(1, 0, 0));
    const auto r = g.update();
    EXPECT_FALSE(r.failed);
  }
  EXPECT_EQ(g.counts().imu, 0u);
  EXPECT_TRUE(g.marginal(4).has_value());
  EXPECT_LT((g.pose(4).translation() - truePose(4).translation()).norm(), 1e-6);
}

TEST(GnssAlignment, RecoversYawAndTranslation) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(1.1, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(-30, 12, 2);
  std::vector<Eigen::Vector3d> enu, map;
  for (int i = 0; i < 20; ++i) {
    enu.emplace_back(3.0 * i, 0.2 * i * i, 0.1 * i);
    map.push_back(T * enu.back());
  }
  const auto fit = fitYawTranslation(enu, map);
  ASSERT_TRUE(fit);
  EXPECT_LT((fit->matrix() - T.matrix()).norm(), 1e-9);
  EXPECT_FALSE(fitYawTranslation({enu[0], enu[0]}, {map[0], map[0]}));
  // A fix 10 m off under a 1 m covariance fails the 99 % gate; 1 m off passes.
  EXPECT_GT(mahalanobis2(Eigen::Vector3d(10, 0, 0), Eigen::Matrix3d::Identity()), 11.34);
  EXPECT_LT(mahalanobis2(Eigen::Vector3d(1, 1, 0), Eigen::Matrix3d::Identity()), 11.34);
}
