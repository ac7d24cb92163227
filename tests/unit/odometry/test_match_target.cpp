// MatchTarget's radius-bounded k-d tree queries against brute force: the
// nearest point within the pairing distance (or none), and normals from the
// neighbours within normal_radius_m only.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "slamnav/odometry/MatchTarget.h"

using namespace slamnav::odometry;

namespace {
Points2 randomCloud(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-5.0, 5.0);
  Points2 pts;
  for (std::size_t i = 0; i < n; ++i) pts.emplace_back(u(rng), u(rng));
  return pts;
}
}  // namespace

TEST(MatchTarget, NearestWithinRadiusMatchesBruteForce) {
  const Points2 pts = randomCloud(2000, 7);
  const MatchTarget target(pts, 0.5);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-6.0, 6.0);
  std::size_t found = 0, none = 0;
  for (int q = 0; q < 2000; ++q) {
    const Eigen::Vector2d p(u(rng), u(rng));
    for (const double radius : {0.02, 0.1, 0.5}) {
      double best = INFINITY;
      std::size_t best_i = 0;
      for (std::size_t i = 0; i < pts.size(); ++i)
        if ((pts[i] - p).squaredNorm() < best) best = (pts[i] - p).squaredNorm(), best_i = i;
      const auto nb = target.nearest(p, radius);
      if (best <= radius * radius) {
        ASSERT_TRUE(nb.has_value()) << "radius " << radius;
        EXPECT_EQ(nb->index, best_i);
        EXPECT_DOUBLE_EQ(nb->distance2, best);
        ++found;
      } else {
        EXPECT_FALSE(nb.has_value()) << "radius " << radius << " nearest at " << std::sqrt(best);
        ++none;
      }
    }
  }
  // Both branches were exercised.
  EXPECT_GT(found, 500u);
  EXPECT_GT(none, 500u);
}

TEST(MatchTarget, PointExactlyAtTheRadiusStillPairs) {
  const MatchTarget target(Points2{{0.0, 0.0}, {10.0, 0.0}, {0.0, 10.0}}, 0.5);
  const auto nb = target.nearest(Eigen::Vector2d(0.25, 0.0), 0.25);
  ASSERT_TRUE(nb.has_value());
  EXPECT_EQ(nb->index, 0u);
  EXPECT_FALSE(target.nearest(Eigen::Vector2d(0.2501, 0.0), 0.25).has_value());
}

TEST(MatchTarget, NormalsUseOnlyNeighboursWithinTheRadius) {
  // A wall along x sampled every 5 cm, plus isolated points 2 m away from it.
  Points2 pts;
  for (int i = 0; i <= 100; ++i) pts.emplace_back(0.05 * i, 0.0);
  pts.emplace_back(2.5, 2.0);
  pts.emplace_back(2.5, -2.0);
  const MatchTarget target(pts, 0.3);
  for (int i = 0; i <= 100; ++i) {
    ASSERT_TRUE(target.hasNormal(std::size_t(i))) << i;
    EXPECT_NEAR(std::abs(target.normal(std::size_t(i)).y()), 1.0, 1e-9) << i;
  }
  // Their nearest neighbours lie beyond the radius: no normal, not a wrong one.
  EXPECT_FALSE(target.hasNormal(101));
  EXPECT_FALSE(target.hasNormal(102));
}
