// The deskew convention end to end on the simulator's own packets: a sweep cast
// during a fast turn, decoded by libs/io's VLP-16 decoder (time_s relative to the
// stamp = the first firing), moved into the base frame and deskewed by
// libs/odometry3d with T_ref_base(t) = T_world_base(stamp)^-1 T_world_base(stamp + t)
// lands on the world surfaces within the range noise; the constant-velocity
// twist of that motion (body frame, (v, w) = log(T(stamp)^-1 T(stamp + dt)) / dt)
// nearly as well; the opposite twist (the sign error) is worse than no deskew.
#include <gtest/gtest.h>

#include <algorithm>

#include "CastSweeps.h"
#include "slamnav/odometry3d/Deskew.h"
#include "slamnav/sim3d/Vlp16.h"

using namespace slamnav;
using namespace slamnav::sim3d;

namespace {
constexpr double kX = 40, kY = 30;
World room() {
  std::vector<Box> walls{{{kX + 0.5, 0}, {0.5, kY + 1}, 0, 15, 0},
                         {{-kX - 0.5, 0}, {0.5, kY + 1}, 0, 15, 0},
                         {{0, kY + 0.5}, {kX + 1, 0.5}, 0, 15, 0},
                         {{0, -kY - 0.5}, {kX + 1, 0.5}, 0, 15, 0}};
  std::vector<Cylinder> poles{{{5, 3}, 0.3, 0, 6}, {{-12, -4}, 0.5, 0, 8}};
  return World(walls, poles, {Plane{Eigen::Vector3d::UnitZ(), 0}}, 4.0);
}
double surfaceDistance(const Eigen::Vector3d& p) {
  double d = std::abs(p.z());
  d = std::min({d, std::abs(p.x() - kX), std::abs(p.x() + kX), std::abs(p.y() - kY), std::abs(p.y() + kY)});
  d = std::min(d, std::abs(std::hypot(p.x() - 5, p.y() - 3) - 0.3));
  d = std::min(d, std::abs(std::hypot(p.x() + 12, p.y() + 4) - 0.5));
  return d;
}
double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, std::size_t(q * double(v.size())))];
}

struct Fixture {
  Trajectory traj;
  Eigen::Isometry3d T_base_lidar;
  double stamp = 0;
  odometry3d::Cloud3 cloud;  // base frame, time_s relative to stamp
  static TrajectoryParams params() {
    TrajectoryParams tp;
    tp.start = {-10, -10, 0};
    tp.segments = "straight 5; left 120 6; straight 30";  // 8 m/s on a 6 m radius: 1.3 rad/s
    tp.cruise_speed_mps = 8;
    tp.ramp_time_s = 0.5;
    tp.static_start_s = 0;
    return tp;
  }
  Fixture() : traj(params()) {
    LidarParams lp;
    lp.range_noise_m = 0.01;
    lp.pose_on_base = {0.5, 0.1, 1.8, 0, 0, 15};
    T_base_lidar = poseFromVector(lp.pose_on_base);
    const Vlp16Simulator lidar(lp, 7);
    const Vlp16Sweep sw = lidar.sweep(15, room(), traj, 1700000000.0);  // in the turn
    stamp = sw.stamp_s;
    cloud = test::decodeToBase(sw, T_base_lidar, 1.0, 100.0);
  }
  Eigen::Isometry3d T_ref_base(double t) const { return traj.pose(stamp).inverse() * traj.pose(stamp + t); }
  /// Surface distances of a base-frame cloud placed at the stamp's true pose.
  std::vector<double> errors(const odometry3d::Cloud3& c) const {
    std::vector<double> e;
    const Eigen::Isometry3d T = traj.pose(stamp);
    for (Eigen::Index i = 0; i < c.xyz.cols(); ++i) e.push_back(surfaceDistance(T * c.xyz.col(i).cast<double>()));
    return e;
  }
};
}  // namespace

TEST(DeskewOnSimulatedSweep, TrueMotionUndistortsToTheNoise) {
  const Fixture f;
  ASSERT_GT(std::abs(f.traj.yawRate(f.stamp)), 1.0);
  ASSERT_GT(f.cloud.size(), 15000u);
  // IMU-like samples of the true motion at 200 Hz over the sweep.
  std::vector<double> t;
  std::vector<Eigen::Isometry3d> T;
  for (int k = -1; k <= 22; ++k) t.push_back(0.005 * k), T.push_back(f.T_ref_base(0.005 * k));
  const auto ds = f.errors(odometry3d::deskew(f.cloud, odometry3d::SweepMotion::fromSamples(t, T)));
  const auto raw = f.errors(f.cloud);
  EXPECT_LT(quantile(ds, 0.5), 0.01);   // sigma 1 cm range noise
  EXPECT_LT(quantile(ds, 0.95), 0.025);
  EXPECT_GT(quantile(raw, 0.95), 0.3);  // 0.8 m of travel and 7 deg of turn in the sweep
}

TEST(DeskewOnSimulatedSweep, ConstantTwistConventionAndSign) {
  const Fixture f;
  const double dt = 0.1;
  const Eigen::Matrix<double, 6, 1> xi = odometry3d::logSe3(f.T_ref_base(dt)) / dt;  // body (v, w)
  EXPECT_GT(xi(0), 7.0);  // forward
  EXPECT_GT(xi(5), 1.0);  // left turn: positive yaw rate
  const auto good = f.errors(odometry3d::deskew(f.cloud, odometry3d::SweepMotion::constantVelocity(xi.head<3>(), xi.tail<3>())));
  const auto wrong = f.errors(odometry3d::deskew(f.cloud, odometry3d::SweepMotion::constantVelocity(-xi.head<3>(), -xi.tail<3>())));
  const auto raw = f.errors(f.cloud);
  EXPECT_LT(quantile(good, 0.5), 0.012);
  EXPECT_LT(quantile(good, 0.95), 0.05);  // the speed ramps within a sweep are not constant
  EXPECT_GT(quantile(wrong, 0.95), 1.5 * quantile(raw, 0.95));
}
