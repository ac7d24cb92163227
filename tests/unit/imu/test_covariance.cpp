// Monte Carlo: errors of noisy preintegration against the noiseless one stay
// consistent with the propagated 9x9 covariance (NEES and 3-sigma bounds).
#include <gtest/gtest.h>

#include "TrueMotion.h"
#include "slamnav/imu/ImuPreintegrator.h"

using namespace slamnav::imu;
using slamnav::imu::test::TrueMotion;

namespace {

PreintegratedImu integrateAll(const std::vector<ImuSample>& samples, const ImuNoiseParams& noise) {
  ImuPreintegrator pre(noise, ImuParams{});
  for (const auto& s : samples) EXPECT_FALSE(pre.add(s).has_value());
  return pre.preintegrated();
}

}  // namespace

TEST(ImuCovariance, MonteCarloErrorsMatchPropagatedCovariance) {
  TrueMotion m;
  ImuNoiseParams noise;
  noise.gyro_noise_density = 5e-3;
  noise.accel_noise_density = 5e-2;
  const double dt = 0.005;
  const int n = 300, runs = 400;
  const PreintegratedImu truth = integrateAll(m.samples(dt, n), noise);
  const Matrix9d info = truth.covariance.inverse();
  const Eigen::Matrix<double, 9, 1> sigma = truth.covariance.diagonal().cwiseSqrt();

  std::mt19937 rng(42);
  double nees_sum = 0.0;
  int inside = 0;
  Matrix9d sample_cov = Matrix9d::Zero();
  for (int r = 0; r < runs; ++r) {
    const PreintegratedImu p =
        integrateAll(m.samples(dt, n, {}, &rng, noise.gyro_noise_density, noise.accel_noise_density), noise);
    Eigen::Matrix<double, 9, 1> e;
    e << logSO3(truth.dR.transpose() * p.dR), p.dv - truth.dv, p.dp - truth.dp;
    nees_sum += e.dot(info * e);
    sample_cov += e * e.transpose() / runs;
    for (int k = 0; k < 9; ++k) inside += std::abs(e[k]) < 3.0 * sigma[k];
  }
  const double nees = nees_sum / runs;  // chi^2 with 9 dof: mean 9, std of the mean 0.21
  EXPECT_GT(nees, 7.5);
  EXPECT_LT(nees, 10.5);
  EXPECT_GT(inside, static_cast<int>(0.985 * 9 * runs));
  for (int k = 0; k < 9; ++k) {
    const double ratio = sample_cov(k, k) / truth.covariance(k, k);
    EXPECT_GT(ratio, 0.75) << k;
    EXPECT_LT(ratio, 1.3) << k;
  }
  RecordProperty("nees", std::to_string(nees));
  std::printf("mean NEES %.3f (expect 9), inside 3 sigma %.4f\n", nees, inside / (9.0 * runs));
}
