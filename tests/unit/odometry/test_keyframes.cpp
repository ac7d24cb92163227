#include <gtest/gtest.h>

#include <cmath>

#include "slamnav/odometry/AdaptiveThreshold.h"
#include "slamnav/odometry/KeyframeSelector.h"

using namespace slamnav;
using namespace slamnav::odometry;

TEST(KeyframeSelector, FirstDistanceAngleTime) {
  KeyframeParams p;
  p.min_distance_m = 1.0;
  p.min_angle_deg = 20;
  p.max_interval_s = 10;
  KeyframeSelector k(p);
  EXPECT_EQ(k.update({0, 0, 0}, 0.0, 0.0), KeyframeReason::First);
  EXPECT_EQ(k.update({0.9, 0, 0}, 1.0, 0.0), KeyframeReason::None);
  EXPECT_EQ(k.update({1.0, 0.1, 0}, 2.0, 0.0), KeyframeReason::Distance);
  EXPECT_EQ(k.update({1.0, 0.1, 19 * M_PI / 180}, 3.0, 0.0), KeyframeReason::None);
  EXPECT_EQ(k.update({1.0, 0.1, -21 * M_PI / 180}, 4.0, 0.0), KeyframeReason::Angle);
  EXPECT_EQ(k.update({1.0, 0.1, -21 * M_PI / 180}, 13.9, 0.0), KeyframeReason::None);
  EXPECT_EQ(k.update({1.0, 0.1, -21 * M_PI / 180}, 14.0, 0.0), KeyframeReason::Time);
}

TEST(KeyframeSelector, DistanceIsMeasuredInTheLastKeyframe) {
  KeyframeParams p;
  p.min_distance_m = 1.0;
  p.min_angle_deg = 180;
  KeyframeSelector k(p);
  k.update({5, 5, 1.0}, 0, 0);
  EXPECT_EQ(k.check({5.5, 5.5, 1.0}, 1, 0), KeyframeReason::None);  // 0.71 m
  EXPECT_EQ(k.check({5.8, 5.8, 1.0}, 1, 0), KeyframeReason::Distance);
}

TEST(KeyframeSelector, SpeedAdaptiveDistanceIsClamped) {
  KeyframeParams p;
  p.speed_adaptive = true;
  p.min_distance_m = 1.0;
  p.max_distance_m = 5.0;
  p.speed_gain_s = 0.5;
  const KeyframeSelector k(p);
  EXPECT_DOUBLE_EQ(k.distanceThreshold(0.5), 1.0);
  EXPECT_DOUBLE_EQ(k.distanceThreshold(6.0), 3.0);
  EXPECT_DOUBLE_EQ(k.distanceThreshold(30.0), 5.0);
  KeyframeSelector s(p);
  s.update({0, 0, 0}, 0, 6.0);
  EXPECT_EQ(s.update({2.5, 0, 0}, 1, 6.0), KeyframeReason::None);      // below 3 m at 6 m/s
  EXPECT_EQ(s.update({2.5, 0, 0}, 1, 1.0), KeyframeReason::Distance);  // slow: 1 m is enough
}

TEST(KeyframeSelector, ParamsValidate) {
  KeyframeParams p;
  p.speed_adaptive = true;
  p.min_distance_m = 3;
  p.max_distance_m = 2;
  EXPECT_THROW(p.validate(), config::InvalidParam);
}

TEST(AdaptiveThreshold, StartsAtInitialThenFollowsThePredictionError) {
  AdaptiveThreshold t(2.0, 0.1, 5.0, 10.0, 0.05);
  EXPECT_NEAR(t.pairingDistance(), 2.0, 1e-12);
  t.update({0.1, 0.0, 0.0}, 0.01);  // robot barely moved: ignored
  EXPECT_NEAR(t.pairingDistance(), 2.0, 1e-12);
  for (int i = 0; i < 10; ++i) t.update({0.1, 0.0, 0.0}, 0.5);
  EXPECT_NEAR(t.sigma(), 0.1, 1e-12);
  EXPECT_NEAR(t.pairingDistance(), 0.3, 1e-12);
  EXPECT_NEAR(t.modelError({0, 0, 0.1}), 2 * 10 * std::sin(0.05), 1e-12);
}
