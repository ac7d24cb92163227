// Keyframe rules: distance, angle, interval, and the speed-adaptive distance.
#include <gtest/gtest.h>

#include "slamnav/slam3d/KeyframeSelector3D.h"

using namespace slamnav::slam3d;

namespace {
Eigen::Isometry3d at(double x, double yaw_deg = 0) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation().x() = x;
  T.linear() = Eigen::AngleAxisd(yaw_deg * M_PI / 180, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return T;
}
}  // namespace

TEST(KeyframeSelector3D, DistanceAngleAndInterval) {
  Keyframe3DParams p;
  p.distance_m = 1.0;
  p.angle_deg = 10;
  p.max_interval_s = 5;
  p.speed_adaptive = false;
  KeyframeSelector3D s(p);
  EXPECT_TRUE(s.decide(0.0, at(0), 0));  // first
  EXPECT_FALSE(s.decide(0.1, at(0.5), 0));
  EXPECT_TRUE(s.decide(0.2, at(1.01), 0));  // 1.01 m from the last keyframe
  EXPECT_FALSE(s.decide(0.3, at(1.01, 9), 0));
  EXPECT_TRUE(s.decide(0.4, at(1.01, 11), 0));
  EXPECT_FALSE(s.decide(5.3, at(1.01, 11), 0));
  EXPECT_TRUE(s.decide(5.5, at(1.01, 11), 0));  // 5.1 s since the last
}

TEST(KeyframeSelector3D, SpeedAdaptiveDistance) {
  Keyframe3DParams p;
  p.distance_m = 1.0;
  p.adaptive_time_s = 0.3;
  p.adaptive_max_m = 3.0;
  KeyframeSelector3D s(p);
  EXPECT_DOUBLE_EQ(s.distanceThreshold(1.0), 1.0);    // slow: the floor
  EXPECT_DOUBLE_EQ(s.distanceThreshold(5.0), 1.5);    // 5 m/s * 0.3 s
  EXPECT_DOUBLE_EQ(s.distanceThreshold(20.0), 3.0);   // fast: the cap
  EXPECT_TRUE(s.decide(0, at(0), 5.0));
  EXPECT_FALSE(s.decide(0.1, at(1.2), 5.0));
  EXPECT_TRUE(s.decide(0.2, at(1.6), 5.0));
}
