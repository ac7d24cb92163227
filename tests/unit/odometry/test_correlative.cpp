#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "CarmenLog.h"
#include "SyntheticWorld.h"
#include "slamnav/odometry/CorrelativeMatcher.h"
#include "slamnav/odometry/IcpMatcher.h"
#include "slamnav/odometry/ScanPreprocessor.h"

using namespace slamnav;
using namespace slamnav::odometry;
using namespace slamnav::odometry::test;

// A guess 2.3 m and 35 deg off: outside ICP's basin, inside the search window.
TEST(CorrelativeMatcher, RecoversAFarOffGuessWhereIcpDoesNot) {
  const World w = room();
  const MatchTarget target(sampleWalls(w, 0.02));
  const common::Pose2 T_true(0.4, -0.3, 0.1);
  const Points2 src = castScan(w, T_true, 360, 2 * M_PI);
  const common::Pose2 guess(T_true.x - 1.8, T_true.y + 1.4, T_true.yaw - 35 * M_PI / 180);

  const MatchResult icp = IcpMatcher(MatcherParams{}, true).match(src, target, guess);
  const common::Pose2 icp_err = common::between(T_true, icp.T_target_source);
  EXPECT_TRUE(!icp.success() || std::hypot(icp_err.x, icp_err.y) > 0.1);

  WideSearchParams p;
  p.linear_window_m = 2.5;
  p.angular_window_deg = 45;
  const CorrelativeMatcher wide(p, MatcherParams{});
  const WideMatchResult r = wide.match(src, target, guess);
  ASSERT_TRUE(r.search.found);
  ASSERT_TRUE(r.match.success()) << toString(r.match.status);
  EXPECT_NEAR(r.search.T_target_source.x, T_true.x, 0.1);  // grid pose: within a couple of cells
  EXPECT_NEAR(r.match.T_target_source.x, T_true.x, 1e-3);
  EXPECT_NEAR(r.match.T_target_source.y, T_true.y, 1e-3);
  EXPECT_NEAR(r.match.T_target_source.yaw, T_true.yaw, 1e-3);
  EXPECT_GT(r.search.score, 0.8);
}

TEST(CorrelativeMatcher, BranchAndBoundEqualsExhaustiveSearch) {
  const World w = room();
  const Points2 tgt = sampleWalls(w, 0.05);
  const Points2 src = castScan(w, common::Pose2(0.2, 0.1, 0.05), 90, 2 * M_PI);
  WideSearchParams p;
  p.linear_window_m = 0.5;
  p.angular_window_deg = 6;
  p.min_score = 0.0;
  WideSearchParams flat = p;
  flat.levels = 1;  // no pyramid: every candidate scored
  const CorrelativeMatcher bnb(p, MatcherParams{}), full(flat, MatcherParams{});
  const WideSearchResult a = bnb.search(src, bnb.gridFor(tgt), {}), b = full.search(src, full.gridFor(tgt), {});
  ASSERT_TRUE(a.found && b.found);
  EXPECT_NEAR(a.score, b.score, 1e-6);
  EXPECT_NEAR(a.T_target_source.x, b.T_target_source.x, 1e-9);
  EXPECT_NEAR(a.T_target_source.yaw, b.T_target_source.yaw, 1e-9);
  EXPECT_LT(a.nodes, b.nodes / 4);  // the bounds prune most of the tree
}

TEST(CorrelativeMatcher, WrongPlaceGivesNoCandidate) {
  const MatchTarget target(sampleWalls(room(), 0.02));
  const World elsewhere = {{{-20, -0.5}, {20, -0.5}}, {{-20, 0.5}, {20, 0.5}}};  // a narrow corridor
  WideSearchParams p;
  p.min_score = 0.6;
  const WideMatchResult r = CorrelativeMatcher(p, MatcherParams{}).match(castScan(elsewhere, {}, 360, 2 * M_PI, 10), target, {});
  EXPECT_FALSE(r.match.success()) << toString(r.match.status) << " score " << r.search.score;
}

// Real data: consecutive Intel scans with the odometry guess spoiled by
// 1.5 m and 25 deg (a loop candidate's typical error); the search then ICP
// must land on the ground-truth relative pose.
TEST(CorrelativeMatcher, IntelScansFromAFarOffGuess) {
  const std::string dir = std::string(SLAMNAV_SHARED_DATASETS) + "/carmen/";
  const auto scans = readFlaser(dir + "intel.log.gz", 40);
  const auto gt = readTum(dir + "intel.gt.tum");
  const PreprocessParams pre;
  WideSearchParams p;
  p.linear_window_m = 2.0;
  p.angular_window_deg = 35;
  const CorrelativeMatcher wide(p, MatcherParams{});
  int ok = 0, tried = 0;
  for (std::size_t i = 0; i + 1 < scans.size(); i += 2, ++tried) {
    const common::Pose2 truth = common::between(gt.at(scans[i].stamp_s), gt.at(scans[i + 1].stamp_s));
    const common::Pose2 spoil(i % 4 ? 1.2 : -1.2, i % 3 ? -0.9 : 0.9, i % 4 ? 25 * M_PI / 180 : -25 * M_PI / 180);
    const MatchTarget target(preprocessScan(toPolar(scans[i]), pre));
    const WideMatchResult r = wide.match(preprocessScan(toPolar(scans[i + 1]), pre), target, truth * spoil);
    const common::Pose2 e = common::between(truth, r.match.T_target_source);
    ok += r.match.success() && std::hypot(e.x, e.y) < 0.1 && std::abs(e.yaw) < 2 * M_PI / 180;
  }
  std::cout << "Intel, guess 1.5 m / 25 deg off: " << ok << " of " << tried << " recovered\n";
  EXPECT_GE(ok, tried * 9 / 10) << ok << " of " << tried;
}

TEST(LikelihoodGrid, HugePointSetsGetCoarserCellsNotGigabytes) {
  const Points2 far_apart = {{-1000.0, -1000.0}, {1000.0, 1000.0}};
  const LikelihoodGrid g(far_apart, 0.05, 0.1, 1.0, 3);
  EXPECT_GT(g.resolution(), 0.5);
  EXPECT_EQ(g.levels(), 3);
  const LikelihoodGrid small(Points2{{0.0, 0.0}, {10.0, 5.0}}, 0.05, 0.1, 1.0, 3);
  EXPECT_DOUBLE_EQ(small.resolution(), 0.05);
  EXPECT_GT(small.at(0, small.cellOf({10.0, 5.0}).x(), small.cellOf({10.0, 5.0}).y()), 0.99f);
}

// Every pyramid level is the maximum of level 0 over the 2^h x 2^h cells
// starting at each cell (clipped at the border), and level 0 is the stamped
// Gaussian: 1 at each point's cell, exp(-d^2 / 2 sigma^2) of the cell offset
// around it, 0 well beyond 3 sigma of every point.
TEST(LikelihoodGrid, PyramidLevelsAreBlockMaximaOfTheField) {
  const Points2 pts = sampleWalls(room(), 0.07);
  const double res = 0.1, sigma = 0.1;
  const LikelihoodGrid g(pts, res, sigma, 0.5, 5);
  ASSERT_EQ(g.levels(), 5);
  const Eigen::Vector2i lo = (g.cellOf(pts.front()) - Eigen::Vector2i::Constant(40)).cwiseMax(0);
  const Eigen::Vector2i hi = g.cellOf(pts.front()) + Eigen::Vector2i::Constant(40);
  for (const auto& p : pts) EXPECT_FLOAT_EQ(g.at(0, g.cellOf(p).x(), g.cellOf(p).y()), 1.0f);
  for (int h = 1; h < g.levels(); ++h)
    for (int y = lo.y(); y <= hi.y(); y += 3)
      for (int x = lo.x(); x <= hi.x(); x += 3) {
        float m = 0.f;
        for (int dy = 0; dy < (1 << h); ++dy)
          for (int dx = 0; dx < (1 << h); ++dx) m = std::max(m, g.at(0, x + dx, y + dy));
        ASSERT_EQ(g.at(h, x, y), m) << "level " << h << " cell " << x << "," << y;
      }
  // Offsets from an isolated point: the kernel, and nothing beyond 3 sigma.
  const LikelihoodGrid one(Points2{{0.0, 0.0}}, res, sigma, 1.0, 2);
  const Eigen::Vector2i o = one.cellOf({0.0, 0.0});
  EXPECT_FLOAT_EQ(one.at(0, o.x() + 1, o.y() + 2), float(std::exp(-0.5 * 5 * res * res / (sigma * sigma))));
  EXPECT_FLOAT_EQ(one.at(0, o.x() - 3, o.y()), float(std::exp(-0.5 * 9 * res * res / (sigma * sigma))));
  EXPECT_EQ(one.at(0, o.x() - 6, o.y()), 0.f);
  EXPECT_EQ(one.at(0, o.x(), o.y() + 6), 0.f);
}

// Level 0 against brute force on a dense point set (5 cm samples, several per
// 10 cm cell, which the grid stamps once per cell), every level of it: each
// cell is the largest kernel value over all points of the max-pyramid.
TEST(LikelihoodGrid, DensePointsStampedOncePerCellEqualBruteForce) {
  const Points2 pts = sampleWalls(room(), 0.03);
  const double res = 0.1, sigma = 0.1;
  const LikelihoodGrid g(pts, res, sigma, 0.5, 4);
  const int r = int(std::ceil(3 * sigma / res));
  std::vector<float> ref(std::size_t(g.width()) * std::size_t(g.height()), 0.f);
  for (const auto& p : pts) {
    const Eigen::Vector2i c = g.cellOf(p);
    for (int dy = -r; dy <= r; ++dy)
      for (int dx = -r; dx <= r; ++dx) {
        const int x = c.x() + dx, y = c.y() + dy;
        if (x < 0 || y < 0 || x >= g.width() || y >= g.height()) continue;
        float& v = ref[std::size_t(y) * std::size_t(g.width()) + std::size_t(x)];
        v = std::max(v, float(std::exp(-0.5 * (dx * dx + dy * dy) * res * res / (sigma * sigma))));
      }
  }
  std::size_t nonzero = 0;
  for (int y = 0; y < g.height(); ++y)
    for (int x = 0; x < g.width(); ++x) {
      ASSERT_EQ(g.at(0, x, y), ref[std::size_t(y) * std::size_t(g.width()) + std::size_t(x)]) << x << "," << y;
      nonzero += g.at(0, x, y) > 0.f;
    }
  EXPECT_GT(nonzero, 500u);
  // The higher levels (their storage held the stamping mask) are block maxima.
  for (int h = 1; h < g.levels(); ++h)
    for (int y = 0; y < g.height(); y += 2)
      for (int x = 0; x < g.width(); x += 2) {
        float m = 0.f;
        for (int dy = 0; dy < (1 << h); ++dy)
          for (int dx = 0; dx < (1 << h); ++dx) m = std::max(m, g.at(0, x + dx, y + dy));
        ASSERT_EQ(g.at(h, x, y), m) << "level " << h << " cell " << x << "," << y;
      }
}
