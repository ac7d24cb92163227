// The car-like trajectory: segments parse strictly, a symmetric loop closes,
// and the derivatives agree with the speed profile and the path curvature.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "slamnav/sim3d/Trajectory.h"

using namespace slamnav::sim3d;

namespace {
TrajectoryParams loop() {
  TrajectoryParams p;
  p.segments = "straight 30; left 90 8; straight 10; left 90 8; straight 30; left 90 8; straight 10; left 90 8";
  p.cruise_speed_mps = 6;
  return p;
}
}  // namespace

TEST(Trajectory, SegmentsParseStrictly) {
  EXPECT_EQ(parseSegments("straight 10; left 90 5;", 2).size(), 4u);  // straight + clothoid/arc/clothoid
  EXPECT_THROW(parseSegments("straight -1", 2), std::invalid_argument);
  EXPECT_THROW(parseSegments("jump 3", 2), std::invalid_argument);
  EXPECT_THROW(parseSegments("left 90", 2), std::invalid_argument);
  EXPECT_THROW(parseSegments("left 5 5", 2), std::invalid_argument);  // smaller than its clothoids
  EXPECT_THROW(parseSegments("straight 1x", 2), std::invalid_argument);
}

TEST(Trajectory, ASymmetricLoopClosesAndHeadingIsContinuous) {
  const Trajectory t(loop());
  const Eigen::Isometry3d a = t.pose(0), b = t.pose(t.duration());
  EXPECT_LT((a.translation() - b.translation()).norm(), 1e-9);
  EXPECT_LT(Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle(), 1e-9);
  // Perimeter: 2 * (30 + 10) + 4 quarter turns; transitions of 3 m make each turn 3 m longer.
  EXPECT_NEAR(t.length(), 80 + 4 * (M_PI / 2 * 8 + 3), 1e-9);  // each turn: arc + one transition length
}

TEST(Trajectory, DerivativesMatchSpeedAndCurvature) {
  const Trajectory t(loop());
  for (double time = 0.5; time < t.duration(); time += 0.37) {
    const Kinematics k = t.kinematics(time);
    // Planar speed equals the profile (roll/pitch do not move the base origin).
    EXPECT_NEAR(k.v_world_mps.head<2>().norm(), t.speed(time), 1e-6) << time;
    EXPECT_NEAR(k.v_world_mps.z(), 0, 1e-9);
    // The body z rate is the path yaw rate up to the small roll/pitch coupling.
    EXPECT_NEAR(k.omega_frame_radps.z(), t.yawRate(time), 0.02 * std::abs(t.yawRate(time)) + 1e-3) << time;
    // Velocity is forward in the yaw frame: no side slip.
    const Eigen::Vector3d fwd = k.T_world_frame.linear().col(0);
    if (t.speed(time) > 0.1) {
      EXPECT_GT(fwd.head<2>().normalized().dot(k.v_world_mps.head<2>().normalized()), 0.9999);
    }
  }
  // At rest at the start: exactly zero motion.
  const Kinematics k0 = t.kinematics(0.5);
  EXPECT_LT(k0.v_world_mps.norm() + k0.a_world_mps2.norm() + k0.omega_frame_radps.norm(), 1e-9);
}

TEST(Trajectory, ValidateNamesTheKey) {
  TrajectoryParams p;
  p.segments = "straight 5";
  p.cruise_speed_mps = 10;  // ramps need 30 m
  try {
    p.validate();
    FAIL();
  } catch (const slamnav::config::InvalidParam& e) {
    EXPECT_EQ(e.key(), "segments");
  }
}
