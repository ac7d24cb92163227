// MatchTarget::nearest with a NearestMemo (the Gauss-Newton correspondence
// reuse) against a fresh search: the same neighbour and the same squared
// distance, bit for bit, on real scans under Gauss-Newton-like pose sequences
// and in the degenerate cases (no neighbour, exact ties, a point exactly at
// the bound, non-finite queries, an empty target).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <optional>
#include <random>

#include "CarmenLog.h"
#include "slamnav/odometry/MatchTarget.h"
#include "slamnav/odometry/ScanPreprocessor.h"

using namespace slamnav::odometry;
using namespace slamnav::odometry::test;
using slamnav::common::Pose2;

namespace {
// The memo's answer equals the fresh one; true when the memo answered without
// searching (it keeps the position of its last search).
bool expectSame(const MatchTarget& t, const Eigen::Vector2d& q, double bound_m, NearestMemo& memo) {
  const NearestMemo before = memo;
  const std::optional<Neighbour> fresh = t.nearest(q, bound_m);
  const std::optional<Neighbour> memoised = t.nearest(q, bound_m, memo);
  EXPECT_EQ(fresh.has_value(), memoised.has_value()) << "q " << q.transpose() << " bound " << bound_m;
  if (fresh && memoised) {
    EXPECT_EQ(fresh->index, memoised->index) << "q " << q.transpose() << " bound " << bound_m;
    EXPECT_EQ(fresh->distance2, memoised->distance2);  // bit for bit
  }
  return before.state == NearestMemo::State::Bounded && memo.qx == before.qx && memo.qy == before.qy;
}

Points2 scanPoints(const CarmenScan& s) { return preprocessScan(toPolar(s), PreprocessParams{}); }
}  // namespace

// CARMEN Intel: scan i + 1 against a 5-scan map, poses converging like
// Gauss-Newton iterations (shrinking random steps), pairing bounds changing
// between calls as between the coarse, fine and alignment stages.
TEST(NearestMemo, RealScansUnderConvergingPosesEqualFreshSearches) {
  const std::string dir = std::string(SLAMNAV_SHARED_DATASETS) + "/carmen/";
  const auto scans = readFlaser(dir + "intel.log.gz", 60);
  ASSERT_GE(scans.size(), 60u);
  std::mt19937 rng(5);
  std::normal_distribution<double> n01(0.0, 1.0);
  std::size_t calls = 0, reused = 0, found = 0;
  for (std::size_t i = 5; i + 1 < scans.size(); i += 6) {
    Points2 map;
    for (std::size_t j = i - 4; j <= i; ++j) {
      const Pose2 T = slamnav::common::between(scans[i].T_odom_base, scans[j].T_odom_base);
      for (const auto& p : scanPoints(scans[j])) map.push_back(T * p);
    }
    const MatchTarget target(voxelDownsample(map, 0.05));
    const Points2 source = scanPoints(scans[i + 1]);
    std::vector<NearestMemo> memo(source.size());
    Pose2 T = slamnav::common::between(scans[i].T_odom_base, scans[i + 1].T_odom_base);
    double step_m = 0.2;
    for (int it = 0; it < 14; ++it, step_m *= 0.4) {
      T = T * Pose2(step_m * n01(rng), step_m * n01(rng), 0.2 * step_m * n01(rng));
      const double bound_m = it % 5 == 4 ? 0.3 : (it < 8 ? 1.0 : 0.15);
      for (std::size_t k = 0; k < source.size(); ++k) {
        const Eigen::Vector2d q = T * source[k];
        reused += expectSame(target, q, bound_m, memo[k]);
        found += target.nearest(q, bound_m).has_value();
        ++calls;
      }
    }
  }
  std::cout << "calls " << calls << ", answered by the memo " << reused << ", with a neighbour " << found << "\n";
  EXPECT_GT(reused, calls / 2);  // it does save searches
  EXPECT_GT(found, calls / 2);
  EXPECT_LT(found, calls);  // and "none" answers were checked too
}

TEST(NearestMemo, NoNeighbourIsReusedAndThenFound) {
  const MatchTarget target(Points2{{0.0, 0.0}, {0.05, 0.0}, {0.1, 0.0}, {0.1, 0.05}});
  NearestMemo memo;
  int reused = 0;
  // From 3 m away towards the points, smaller and smaller steps.
  for (double x = 3.0; x > 0.1; x -= 0.02) reused += expectSame(target, {x, 0.5}, 1.0, memo);
  EXPECT_GT(reused, 10);
  // Bounds below and above the distance, on the same memo.
  for (double b : {0.01, 0.2, 0.45, 0.5, 0.55, 2.0}) expectSame(target, {0.3, 0.5}, b, memo);
}

TEST(NearestMemo, ExactTiesGiveTheSearchsChoice) {
  // Two points at exactly equal distance from every query on x = 0 (dx = +-1).
  const MatchTarget target(Points2{{-1.0, 0.0}, {1.0, 0.0}, {0.0, 5.0}});
  NearestMemo memo;
  for (int k = 0; k < 50; ++k) expectSame(target, {0.0, 0.001 * k}, 2.0, memo);
  // Leaving the tie and coming back to it.
  for (double x : {1e-3, 1e-6, 0.0, -1e-9, 0.0, 0.0}) expectSame(target, {x, 0.02}, 2.0, memo);
}

TEST(NearestMemo, PointExactlyAtTheBoundPairs) {
  // d2 = 0.25 exactly: pairs with a bound of 0.5 (the search's just-above rule).
  const MatchTarget target(Points2{{0.0, 0.0}, {3.0, 3.0}});
  NearestMemo memo;
  for (double x : {0.4, 0.45, 0.49, 0.499, 0.5, 0.5, 0.5000001, 0.5, 0.51, 0.5}) {
    expectSame(target, {x, 0.0}, 0.5, memo);
    EXPECT_EQ(target.nearest({x, 0.0}, 0.5, memo).has_value(), x <= 0.5) << x;
  }
}

TEST(NearestMemo, NonFiniteQueriesAndEmptyTargets) {
  const MatchTarget target(Points2{{0.0, 0.0}, {1.0, 0.0}});
  NearestMemo memo;
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector2d& q : {Eigen::Vector2d(0.1, 0.0), Eigen::Vector2d(0.1, 0.0), Eigen::Vector2d(nan, 0.0),
                                   Eigen::Vector2d(0.1, 0.0), Eigen::Vector2d(inf, 0.0), Eigen::Vector2d(0.9, 0.0),
                                   Eigen::Vector2d(1e12, 0.0), Eigen::Vector2d(0.9, 0.0)})
    expectSame(target, q, 0.5, memo);
  const MatchTarget empty(Points2{});
  NearestMemo m2;
  EXPECT_FALSE(empty.nearest({0.0, 0.0}, 1.0, m2).has_value());
}

TEST(NearestMemo, TargetsHaveDistinctIds) {
  const MatchTarget a(Points2{{0.0, 0.0}}), b(Points2{{0.0, 0.0}});
  EXPECT_NE(a.id(), b.id());
}

// The libm-free floor the grid queries, voxel keys and likelihood cells use.
#include "slamnav/odometry/FastFloor.h"

TEST(FastFloor, EqualsStdFloorEverywhere) {
  using slamnav::odometry::detail::floorToLong;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> wide(-1e9, 1e9), narrow(-3.0, 3.0);
  for (int i = 0; i < 200000; ++i)
    for (const double v : {wide(rng), narrow(rng), std::round(narrow(rng)), std::nextafter(std::round(wide(rng)), 0.0)})
      ASSERT_EQ(floorToLong(v), long(std::floor(v))) << v;
  for (int i = 0; i < 1000; ++i) {
    const double v = wide(rng);
    ASSERT_EQ(slamnav::odometry::detail::floorToInt(v), int(std::floor(v))) << v;
  }
  for (const double v : {0.0, -0.0, 1.0, -1.0, 0.5, -0.5, 1e-300, -1e-300, 4503599627370495.5, -4503599627370495.5,
                         4503599627370496.0, -4503599627370497.0, 1e15 + 0.5, -1e15 - 0.5})
    EXPECT_EQ(floorToLong(v), long(std::floor(v))) << v;
}
