// Simulated IMU readings are consistent with the ground truth: libs/imu's
// preintegrator over noise-free readings reproduces the true motion of the
// IMU frame over 1 s, and the noise has the discretised densities.
#include <gtest/gtest.h>

#include <cmath>

#include "slamnav/imu/ImuPreintegrator.h"
#include "slamnav/sim3d/ImuSimulator.h"

using namespace slamnav;
using namespace slamnav::sim3d;

namespace {
TrajectoryParams turning() {
  TrajectoryParams p;
  p.segments = "straight 10; left 120 8; right 90 6; straight 20";
  p.cruise_speed_mps = 7;
  p.ramp_time_s = 2;
  p.static_start_s = 1;
  return p;
}

ImuSimParams noiseOff() {
  ImuSimParams p;
  p.gyro_noise_density = p.accel_noise_density = p.gyro_bias_random_walk = p.accel_bias_random_walk = 0;
  p.pose_on_base = {0.4, -0.2, 1.1, 2, -3, 30};  // lever arm and a rotated IMU
  return p;
}

imu::NavState stateOf(const Kinematics& k) {
  return {k.T_world_frame.linear(), k.T_world_frame.translation(), k.v_world_mps};
}
}  // namespace

TEST(ImuSim, ReadsGravityUpAtRest) {
  const Trajectory traj(turning());
  ImuSimParams p = noiseOff();
  p.pose_on_base = {0, 0, 0, 0, 0, 0};
  const ImuSimulator imu(p, 1);
  const auto s = imu.ideal(traj, 0.5);
  EXPECT_NEAR(s.accel_mps2.z(), p.gravity_mps2, 1e-9);
  EXPECT_LT(s.accel_mps2.head<2>().norm() + s.gyro_radps.norm(), 1e-9);
}

TEST(ImuSim, PreintegratedNoiseFreeReadingsReproduceGroundTruthOverOneSecond) {
  const Trajectory traj(turning());
  const ImuSimParams p = noiseOff();
  const Eigen::Isometry3d T_b_i = poseFromVector(p.pose_on_base);
  imu::ImuNoiseParams noise;  // only the covariance uses it
  imu::ImuParams ip;
  ip.gravity_mps2 = p.gravity_mps2;
  // Several 1 s windows: ramp, turns (with roll), the S-bend.
  for (double t0 : {2.0, 4.0, 5.5, 7.0}) {
    SCOPED_TRACE(t0);
    ImuSimulator imu(p, 1);
    imu::ImuPreintegrator pre(noise, ip);
    const auto i0 = std::size_t(std::lround(t0 * p.rate_hz));
    for (std::size_t k = i0; k <= i0 + std::size_t(p.rate_hz); ++k) ASSERT_FALSE(pre.add(imu.ideal(traj, imu.stampOf(k))));
    const double t1 = t0 + 1.0;
    const imu::NavState predicted = imu::predict(stateOf(traj.kinematics(t0, T_b_i)), pre.preintegrated(), ip.gravity_mps2);
    const imu::NavState truth = stateOf(traj.kinematics(t1, T_b_i));
    EXPECT_LT(Eigen::AngleAxisd(predicted.R_w_b.transpose() * truth.R_w_b).angle(), 3e-5);
    EXPECT_LT((predicted.v_w_b - truth.v_w_b).norm(), 5e-4);
    EXPECT_LT((predicted.p_w_b - truth.p_w_b).norm(), 3e-4);
    EXPECT_GT((truth.p_w_b - traj.kinematics(t0, T_b_i).T_world_frame.translation()).norm(), 3.0);  // it moved
  }
}

TEST(ImuSim, WhiteNoiseAndBiasWalkHaveTheDiscretisedSigmas) {
  TrajectoryParams tp;
  tp.segments = "straight 30";
  tp.static_start_s = 200;  // at rest throughout the test
  const Trajectory traj(tp);
  ImuSimParams p = noiseOff();
  p.gyro_noise_density = 1e-3;
  p.accel_noise_density = 2e-2;
  ImuSimulator imu(p, 3);
  const auto ideal = imu.ideal(traj, 0);
  const int n = 20000;
  double sg = 0, sa = 0;
  for (int k = 0; k < n; ++k) {
    const auto r = imu.next(traj);
    sg += (r.sample.gyro_radps - ideal.gyro_radps).squaredNorm();
    sa += (r.sample.accel_mps2 - ideal.accel_mps2).squaredNorm();
  }
  const double dt = 1 / p.rate_hz;
  EXPECT_NEAR(std::sqrt(sg / (3 * n)), p.gyro_noise_density / std::sqrt(dt), 0.02 * p.gyro_noise_density / std::sqrt(dt));
  EXPECT_NEAR(std::sqrt(sa / (3 * n)), p.accel_noise_density / std::sqrt(dt), 0.02 * p.accel_noise_density / std::sqrt(dt));

  // Bias random walk: after T seconds the bias has sigma = density * sqrt(T), over many independent IMUs.
  ImuSimParams w = noiseOff();
  w.gyro_bias_random_walk = 1e-3;
  const int runs = 300, steps = 400;  // 2 s
  double var = 0;
  for (int r = 0; r < runs; ++r) {
    ImuSimulator s(w, 100 + r);
    ImuReading last;
    for (int k = 0; k <= steps; ++k) last = s.next(traj);
    var += last.true_bias.gyro_radps.squaredNorm() / 3;
  }
  EXPECT_NEAR(std::sqrt(var / runs), w.gyro_bias_random_walk * std::sqrt(steps * dt), 0.1 * 1e-3 * std::sqrt(2.0));
}
