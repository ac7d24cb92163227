#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

#include "slamnav/imu/So3.h"
#include "slamnav/imu/StaticInitializer.h"

using namespace slamnav::imu;

namespace {

std::vector<ImuSample> stationary(double roll, double pitch, const Eigen::Vector3d& bg, double g, double seconds,
                                  double gyro_std, double accel_std, unsigned seed) {
  const Eigen::Matrix3d R_w_b = (Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                                 Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX())).toRotationMatrix();
  std::mt19937 rng(seed);
  std::normal_distribution<double> N(0.0, 1.0);
  std::vector<ImuSample> out;
  for (int k = 0; k <= static_cast<int>(seconds * 200); ++k) {
    ImuSample s;
    s.stamp_s = k / 200.0;
    s.gyro_radps = bg + gyro_std * Eigen::Vector3d(N(rng), N(rng), N(rng));
    s.accel_mps2 = R_w_b.transpose() * Eigen::Vector3d(0, 0, g) + accel_std * Eigen::Vector3d(N(rng), N(rng), N(rng));
    out.push_back(s);
  }
  return out;
}

}  // namespace

TEST(StaticInit, RecoversGyroBiasAndTilt) {
  const Eigen::Vector3d bg(0.004, -0.0025, 0.0012);
  const double roll = 0.05, pitch = -0.08, g = 9.798;
  const auto samples = stationary(roll, pitch, bg, g, 3.0, 2e-3, 2e-2, 1);
  const StaticInitResult r = initializeStatic(samples, StaticInitParams{}, g);
  ASSERT_EQ(r.status, StaticInitStatus::Ok) << toString(r.status);
  EXPECT_LT((r.gyro_bias_radps - bg).norm(), 5e-4);
  EXPECT_NEAR(r.roll_rad, roll, 1e-3);
  EXPECT_NEAR(r.pitch_rad, pitch, 1e-3);
  // The estimated attitude maps measured specific force to world "up".
  EXPECT_NEAR((r.R_w_b.transpose() * Eigen::Vector3d::UnitZ()).dot(samples[0].accel_mps2.normalized()), 1.0, 1e-3);
}

TEST(StaticInit, NoisyShortWindowIsNotConverged) {
  StaticInitParams p;
  p.min_duration_s = 0.5;
  p.max_gyro_mean_std_radps = 1e-4;
  const auto samples = stationary(0, 0, Eigen::Vector3d::Zero(), 9.80665, 0.6, 0.02, 0.02, 2);
  EXPECT_EQ(initializeStatic(samples, p, 9.80665).status, StaticInitStatus::BiasNotConverged);
}

TEST(StaticInit, RejectsShortMovingAndWrongGravity) {
  const StaticInitParams p;
  EXPECT_EQ(initializeStatic(stationary(0, 0, Eigen::Vector3d::Zero(), 9.8, 0.5, 1e-3, 1e-2, 3), p, 9.8).status,
            StaticInitStatus::TooShort);
  EXPECT_EQ(initializeStatic(stationary(0, 0, Eigen::Vector3d::Zero(), 9.8, 2.0, 0.2, 1e-2, 4), p, 9.8).status,
            StaticInitStatus::Moving);
  EXPECT_EQ(initializeStatic(stationary(0, 0, Eigen::Vector3d::Zero(), 9.8 * 1.1, 2.0, 1e-3, 1e-2, 5), p, 9.8).status,
            StaticInitStatus::BadGravity);
  EXPECT_EQ(initializeStatic({}, p, 9.8).status, StaticInitStatus::TooShort);
}
