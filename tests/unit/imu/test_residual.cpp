// The 15-dim IMU factor residual: zero at the truth, analytic Jacobians equal
// to numeric ones, information is symmetric positive definite.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "TrueMotion.h"
#include "slamnav/imu/ImuPreintegrator.h"
#include "slamnav/imu/ImuResidual.h"

using namespace slamnav::imu;
using slamnav::imu::test::TrueMotion;

namespace {

struct Fixture {
  TrueMotion m;
  PreintegratedImu pre;
  ImuFactorEnds ends;
  Fixture() {
    const ImuBias bias{{0.01, 0.02, -0.01}, {0.1, -0.1, 0.05}};
    ImuPreintegrator p(ImuNoiseParams{}, ImuParams{}, bias);
    for (const auto& s : m.samples(0.005, 200, bias)) p.add(s);
    pre = p.preintegrated();
    ends = {m.start, m.at(1.0), bias, bias};
  }
};

template <int N, class Perturb>
Eigen::Matrix<double, 15, N> numericJacobian(const ImuFactorEnds& x, const PreintegratedImu& pre, double g,
                                             Perturb perturb) {
  Eigen::Matrix<double, 15, N> J;
  const double h = 1e-6;
  for (int k = 0; k < N; ++k) {
    Eigen::Matrix<double, N, 1> d = Eigen::Matrix<double, N, 1>::Zero();
    d[k] = h;
    const Vector15d rp = imuResidual(perturb(x, d), pre, g);
    const Vector15d rm = imuResidual(perturb(x, Eigen::Matrix<double, N, 1>(-d)), pre, g);
    J.col(k) = (rp - rm) / (2 * h);
  }
  return J;
}

}  // namespace

TEST(ImuResidual, ZeroAtTruth) {
  Fixture f;
  EXPECT_LT(imuResidual(f.ends, f.pre, f.m.gravity_mps2).norm(), 1e-4);
}

TEST(ImuResidual, AnalyticJacobiansMatchNumeric) {
  Fixture f;
  ImuFactorEnds x = f.ends;  // away from the optimum so every term is active
  x.state_j = retract(x.state_j, (Vector9d() << 0.05, -0.03, 0.02, 0.2, -0.1, 0.3, 0.1, 0.05, -0.2).finished());
  x.bias_i = retract(x.bias_i, (Vector6d() << 3e-3, -2e-3, 1e-3, 0.05, 0.02, -0.03).finished());
  x.bias_j = retract(x.bias_j, (Vector6d() << 1e-3, 1e-3, 1e-3, 0.01, 0.01, 0.01).finished());
  const double g = f.m.gravity_mps2;
  const ImuLinearization L = linearizeImuResidual(x, f.pre, g);
  const auto Ji = numericJacobian<9>(x, f.pre, g, [](ImuFactorEnds e, const Vector9d& d) {
    e.state_i = retract(e.state_i, d);
    return e;
  });
  const auto Jj = numericJacobian<9>(x, f.pre, g, [](ImuFactorEnds e, const Vector9d& d) {
    e.state_j = retract(e.state_j, d);
    return e;
  });
  const auto Jbi = numericJacobian<6>(x, f.pre, g, [](ImuFactorEnds e, const Vector6d& d) {
    e.bias_i = retract(e.bias_i, d);
    return e;
  });
  const auto Jbj = numericJacobian<6>(x, f.pre, g, [](ImuFactorEnds e, const Vector6d& d) {
    e.bias_j = retract(e.bias_j, d);
    return e;
  });
  EXPECT_LT((L.J_state_i - Ji).cwiseAbs().maxCoeff(), 1e-5) << "\n" << L.J_state_i - Ji;
  EXPECT_LT((L.J_state_j - Jj).cwiseAbs().maxCoeff(), 1e-5) << "\n" << L.J_state_j - Jj;
  EXPECT_LT((L.J_bias_i - Jbi).cwiseAbs().maxCoeff(), 1e-5) << "\n" << L.J_bias_i - Jbi;
  EXPECT_LT((L.J_bias_j - Jbj).cwiseAbs().maxCoeff(), 1e-5) << "\n" << L.J_bias_j - Jbj;
}

TEST(ImuResidual, InformationIsSymmetricPositiveDefinite) {
  Fixture f;
  ImuNoiseParams noise;
  ImuPreintegrator p(noise, ImuParams{});
  for (const auto& s : f.m.samples(0.005, 200)) p.add(s);
  const Matrix15d info = imuInformation(p.preintegrated(), noise);
  EXPECT_LT((info - info.transpose()).norm() / info.norm(), 1e-9);
  const Eigen::SelfAdjointEigenSolver<Matrix15d> es(0.5 * (info + info.transpose()));
  EXPECT_GT(es.eigenvalues().minCoeff(), 0.0);
  const double qg = noise.gyro_bias_random_walk * noise.gyro_bias_random_walk * 1.0;
  EXPECT_NEAR(info(9, 9), 1.0 / qg, 1e-6 / qg);
}
