// Ray casting: exact distances to analytic shapes, and the grid-accelerated
// World agrees with brute force over every shape on random rays.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "slamnav/sim3d/World.h"

using namespace slamnav::sim3d;

namespace {
Ray ray(Eigen::Vector3d o, Eigen::Vector3d d) { return {o, d.normalized()}; }
}  // namespace

TEST(Primitives, BoxHitFromOutsideAndInsideAtTheRightFace) {
  const Box b{{10, 0}, {1, 2}, 0, 3, 0};
  EXPECT_NEAR(*intersect(ray({0, 0, 1}, {1, 0, 0}), b, 100), 9.0, 1e-12);
  EXPECT_NEAR(*intersect(ray({10, 0, 1}, {0, 1, 0}), b, 100), 2.0, 1e-12);  // from inside: the exit face
  EXPECT_FALSE(intersect(ray({0, 0, 4}, {1, 0, 0}), b, 100));               // passes above
  EXPECT_FALSE(intersect(ray({0, 0, 1}, {1, 0, 0}), b, 8.5));               // beyond t_max
  // Rotated by 45 deg: the corner points at the ray, at distance sqrt(2)/2 * (1 + 1)... from the centre.
  const Box r{{10, 0}, {1, 1}, 0, 3, M_PI / 4};
  EXPECT_NEAR(*intersect(ray({0, 0, 1}, {1, 0, 0}), r, 100), 10 - std::sqrt(2.0), 1e-12);
  // Top face seen from above.
  EXPECT_NEAR(*intersect(ray({10, 0, 5}, {0, 0, -1}), b, 100), 2.0, 1e-12);
}

TEST(Primitives, CylinderSideAndCap) {
  const Cylinder c{{5, 0}, 0.5, 0, 2};
  EXPECT_NEAR(*intersect(ray({0, 0, 1}, {1, 0, 0}), c, 100), 4.5, 1e-12);
  EXPECT_NEAR(*intersect(ray({5, 0, 4}, {0, 0, -1}), c, 100), 2.0, 1e-12);
  // Tangent-ish miss and a slanted hit on the side at z within the caps.
  EXPECT_FALSE(intersect(ray({0, 0.51, 1}, {1, 0, 0}), c, 100));
  const auto t = intersect(ray({0, 0, 0.5}, {4.5, 0, 1}), c, 100);
  ASSERT_TRUE(t);
  EXPECT_NEAR(*t, std::hypot(4.5, 1.0), 1e-9);
}

TEST(Primitives, PlaneFromBothSides) {
  const Plane g{Eigen::Vector3d::UnitZ(), 0};
  EXPECT_NEAR(*intersect(ray({0, 0, 2}, {1, 0, -1}), g, 100), 2 * std::sqrt(2.0), 1e-12);
  EXPECT_FALSE(intersect(ray({0, 0, 2}, {1, 0, 1}), g, 100));
  EXPECT_NEAR(*intersect(ray({0, 0, -1}, {0, 0, 1}), g, 100), 1.0, 1e-12);
}

TEST(World, GridCastEqualsBruteForceOverEveryShape) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-60, 60), h(0.2, 8), s(0.2, 6), a(-M_PI, M_PI);
  std::vector<Box> boxes;
  std::vector<Cylinder> cyls;
  for (int i = 0; i < 300; ++i) boxes.push_back({{u(rng), u(rng)}, {s(rng), s(rng)}, 0, h(rng), a(rng), 1});
  for (int i = 0; i < 300; ++i) cyls.push_back({{u(rng), u(rng)}, 0.1 + 0.1 * s(rng), 0, h(rng), 2});
  const std::vector<Plane> planes{{Eigen::Vector3d::UnitZ(), 0, 3}};
  const World world(boxes, cyls, planes, 3.0);
  int hits = 0;
  for (int i = 0; i < 5000; ++i) {
    const Ray r = ray({u(rng), u(rng), 1.8}, {std::cos(a(rng)), std::sin(a(rng)), 0.3 * (u(rng) / 60)});
    double best = 80;
    bool any = false;
    for (const auto& b : boxes)
      if (auto t = intersect(r, b, best)) best = *t, any = true;
    for (const auto& c : cyls)
      if (auto t = intersect(r, c, best)) best = *t, any = true;
    for (const auto& p : planes)
      if (auto t = intersect(r, p, best)) best = *t, any = true;
    const auto got = world.castRay(r, 80);
    ASSERT_EQ(any, got.has_value()) << i;
    if (any) {
      ++hits;
      ASSERT_NEAR(got->range_m, best, 1e-9) << i;
    }
  }
  EXPECT_GT(hits, 3700);
}

TEST(World, RaysFromOutsideTheGridAndStraightDown) {
  const World world({Box{{0, 0}, {1, 1}, 0, 2, 0}}, {}, {}, 4.0);
  EXPECT_NEAR(world.castRay(ray({-50, 0, 1}, {1, 0, 0}), 100)->range_m, 49.0, 1e-12);
  EXPECT_NEAR(world.castRay(ray({0, 0, 10}, {0, 0, -1}), 100)->range_m, 8.0, 1e-12);
  EXPECT_FALSE(world.castRay(ray({-50, 0, 1}, {-1, 0, 0}), 100));
}
