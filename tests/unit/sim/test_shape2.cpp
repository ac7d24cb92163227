#include <gtest/gtest.h>

#include <cmath>

#include "slamnav/sim/Shape2.h"

using slamnav::sim::Shape2;

TEST(Shape2, CircleSignedDistanceAndRay) {
  const Shape2 c = Shape2::circle({2, 0}, 0.5);
  EXPECT_NEAR(c.signedDistance({0, 0}), 1.5, 1e-12);
  EXPECT_NEAR(c.signedDistance({2, 0}), -0.5, 1e-12);
  const auto hit = c.rayHit({0, 0}, {1, 0});
  ASSERT_TRUE(hit);
  EXPECT_NEAR(*hit, 1.5, 1e-12);
  EXPECT_FALSE(c.rayHit({0, 0}, {-1, 0}));
  EXPECT_FALSE(c.rayHit({0, 0}, {0, 1}));
}

TEST(Shape2, RectangleDistanceInsideOutsideAndRay) {
  const Shape2 r = Shape2::rectangle(1, -1, 3, 1);
  EXPECT_NEAR(r.signedDistance({0, 0}), 1.0, 1e-12);
  EXPECT_NEAR(r.signedDistance({2, 0}), -1.0, 1e-12);
  EXPECT_NEAR(r.signedDistance({4, 2}), std::sqrt(2.0), 1e-12);
  const auto hit = r.rayHit({0, 0.5}, {1, 0});
  ASSERT_TRUE(hit);
  EXPECT_NEAR(*hit, 1.0, 1e-12);
  EXPECT_NEAR(*r.rayHit({2, 0}, {1, 0}), 0.0, 1e-12);  // from inside
}

TEST(Shape2, DistanceBetweenShapesAndTransform) {
  const Shape2 body = Shape2::rectangle(-0.5, -0.25, 0.5, 0.25);
  EXPECT_NEAR(body.distanceTo(Shape2::circle({2, 0}, 0.5)), 1.0, 1e-12);
  EXPECT_LT(body.distanceTo(Shape2::circle({0.6, 0}, 0.2)), 0.0);
  const Shape2 turned = body.transformed(1, 1, M_PI / 2);  // now 0.5 wide in x, 1.0 tall in y
  EXPECT_NEAR(turned.signedDistance({1, 2}), 0.5, 1e-9);
  EXPECT_NEAR(turned.signedDistance({2, 1}), 0.75, 1e-9);
  EXPECT_NEAR(body.distanceTo(Shape2::rectangle(1.5, -1, 2, 1)), 1.0, 1e-12);
}
