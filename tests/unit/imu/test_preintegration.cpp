// Preintegration against analytic motion, bias Jacobians against re-integration,
// and the returned problems for bad sample stamps.
#include <gtest/gtest.h>

#include <array>

#include "TrueMotion.h"
#include "slamnav/imu/ImuPreintegrator.h"

using namespace slamnav::imu;
using slamnav::imu::test::TrueMotion;

namespace {

PreintegratedImu integrateAll(const std::vector<ImuSample>& samples, const ImuBias& bias_lin,
                              const ImuParams& params = {}) {
  ImuPreintegrator pre(ImuNoiseParams{}, params, bias_lin);
  for (const auto& s : samples) EXPECT_FALSE(pre.add(s).has_value());
  return pre.preintegrated();
}

double rotationError(const Eigen::Matrix3d& A, const Eigen::Matrix3d& B) { return logSO3(A.transpose() * B).norm(); }

}  // namespace

TEST(ImuPreintegrator, PredictMatchesAnalyticMotion) {
  TrueMotion m;
  const double dt = 0.005, T = 2.0;
  const int n = static_cast<int>(T / dt);
  const ImuBias bias{{0.01, -0.02, 0.005}, {0.1, -0.05, 0.2}};
  const PreintegratedImu pre = integrateAll(m.samples(dt, n, bias), bias);
  EXPECT_NEAR(pre.dt_s, T, 1e-12);
  const NavState truth = m.at(T);
  const NavState pred = predict(m.start, pre, m.gravity_mps2);
  EXPECT_LT(rotationError(pred.R_w_b, truth.R_w_b), 1e-9);
  EXPECT_LT((pred.v_w_b - truth.v_w_b).norm(), 1e-4);
  EXPECT_LT((pred.p_w_b - truth.p_w_b).norm(), 1e-4);
  // Gravity-free increments: at rest-equivalent motion they do not contain g.
  EXPECT_LT((pre.dv - m.start.R_w_b.transpose() * (truth.v_w_b - m.start.v_w_b -
                                                    gravityVector(m.gravity_mps2) * T)).norm(), 1e-4);
}

TEST(ImuPreintegrator, ErrorShrinksQuadraticallyWithRate) {
  TrueMotion m;
  auto err = [&](double dt) {
    const PreintegratedImu pre = integrateAll(m.samples(dt, static_cast<int>(1.0 / dt + 0.5)), {});
    return (predict(m.start, pre, m.gravity_mps2).p_w_b - m.at(1.0).p_w_b).norm();
  };
  const double e1 = err(0.01), e2 = err(0.005);
  EXPECT_GT(e1 / e2, 3.0);  // midpoint rule: ~4x per halving
}

TEST(ImuPreintegrator, BiasJacobiansMatchReintegration) {
  TrueMotion m;
  const auto samples = m.samples(0.01, 150);
  const ImuBias b0{{0.02, -0.01, 0.03}, {0.2, 0.1, -0.1}};
  const PreintegratedImu p0 = integrateAll(samples, b0);
  const double h = 1e-6;
  for (int k = 0; k < 6; ++k) {
    ImuBias b = b0;
    (k < 3 ? b.gyro_radps : b.accel_mps2)[k % 3] += h;
    const PreintegratedImu p = integrateAll(samples, b);
    const Eigen::Vector3d dR = logSO3(p0.dR.transpose() * p.dR) / h;
    const Eigen::Vector3d dv = (p.dv - p0.dv) / h, dp = (p.dp - p0.dp) / h;
    const Eigen::Vector3d aR = k < 3 ? Eigen::Vector3d(p0.dR_dbg.col(k)) : Eigen::Vector3d::Zero();
    const Eigen::Vector3d av = k < 3 ? p0.dv_dbg.col(k) : p0.dv_dba.col(k - 3);
    const Eigen::Vector3d ap = k < 3 ? p0.dp_dbg.col(k) : p0.dp_dba.col(k - 3);
    EXPECT_LT((dR - aR).norm(), 1e-5) << "bias component " << k;
    EXPECT_LT((dv - av).norm(), 1e-5 * (1 + av.norm())) << "bias component " << k;
    EXPECT_LT((dp - ap).norm(), 1e-5 * (1 + ap.norm())) << "bias component " << k;
  }
}

TEST(ImuPreintegrator, FirstOrderBiasUpdateApproximatesReintegration) {
  TrueMotion m;
  const auto samples = m.samples(0.005, 200);
  const PreintegratedImu p0 = integrateAll(samples, {});
  // Error of the corrected increments against re-integration at bias s * b1.
  auto errors = [&](double s) {
    const ImuBias b{s * Eigen::Vector3d(2e-3, -1e-3, 1.5e-3), s * Eigen::Vector3d(0.02, -0.03, 0.01)};
    const PreintegratedImu p1 = integrateAll(samples, b);
    const ImuIncrements c = correctedIncrements(p0, b);
    return std::array<double, 4>{logSO3(c.dR.transpose() * p1.dR).norm(), (c.dv - p1.dv).norm(),
                                 (c.dp - p1.dp).norm(), (p0.dv - p1.dv).norm()};
  };
  const auto e1 = errors(1.0), e2 = errors(0.5);
  EXPECT_LT(e1[0], 1e-6);
  EXPECT_LT(e1[1], 1e-4);
  EXPECT_LT(e1[2], 1e-4);
  EXPECT_LT(e1[1], 0.02 * e1[3]);  // the correction removes > 98% of the change
  EXPECT_GT(e1[1] / e2[1], 3.5);   // what is left is second order in the bias change
  EXPECT_GT(e1[2] / e2[2], 3.5);
}

TEST(ImuPreintegrator, BadStampsAreReturnedAndIgnored) {
  ImuParams params;
  params.max_sample_gap_s = 0.05;
  ImuPreintegrator pre(ImuNoiseParams{}, params);
  TrueMotion m;
  ASSERT_FALSE(pre.add(m.sample(0.00)));
  ASSERT_FALSE(pre.add(m.sample(0.01)));
  const PreintegratedImu before = pre.preintegrated();

  auto same = pre.add(m.sample(0.01));
  ASSERT_TRUE(same);
  EXPECT_EQ(same->kind, SampleProblemKind::NonIncreasingStamp);
  auto back = pre.add(m.sample(0.005));
  ASSERT_TRUE(back);
  EXPECT_EQ(back->kind, SampleProblemKind::NonIncreasingStamp);
  EXPECT_DOUBLE_EQ(back->previous_stamp_s, 0.01);
  auto gap = pre.add(m.sample(0.2));
  ASSERT_TRUE(gap);
  EXPECT_EQ(gap->kind, SampleProblemKind::GapTooLarge);
  EXPECT_NE(gap->message.find("max_sample_gap_s"), std::string::npos);
  ImuSample bad = m.sample(0.02);
  bad.accel_mps2.x() = std::nan("");
  auto nan = pre.add(bad);
  ASSERT_TRUE(nan);
  EXPECT_EQ(nan->kind, SampleProblemKind::NonFinite);

  EXPECT_EQ(pre.samples(), 2u);
  EXPECT_DOUBLE_EQ(pre.preintegrated().dt_s, before.dt_s);
  EXPECT_EQ(pre.preintegrated().dv, before.dv);
  EXPECT_FALSE(pre.add(m.sample(0.02)));  // the stream continues from 0.01
  EXPECT_NEAR(pre.preintegrated().dt_s, 0.02, 1e-12);
}

TEST(ImuPreintegrator, RestartChainsKeyframeIntervals) {
  TrueMotion m;
  ImuPreintegrator pre(ImuNoiseParams{}, ImuParams{});
  for (int k = 0; k <= 100; ++k) pre.add(m.sample(k * 0.01));
  const NavState mid = predict(m.start, pre.preintegrated(), m.gravity_mps2);
  pre.restart({});
  for (int k = 101; k <= 200; ++k) pre.add(m.sample(k * 0.01));
  EXPECT_NEAR(pre.preintegrated().dt_s, 1.0, 1e-9);
  const NavState end = predict(mid, pre.preintegrated(), m.gravity_mps2);
  EXPECT_LT((end.p_w_b - m.at(2.0).p_w_b).norm(), 1e-3);
}
