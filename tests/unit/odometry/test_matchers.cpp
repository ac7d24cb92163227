#include <gtest/gtest.h>

#include <cmath>
#include <Eigen/LU>
#include <random>

#include "SyntheticWorld.h"
#include "slamnav/odometry/ScanMatcher.h"

using namespace slamnav;
using namespace slamnav::odometry;
using namespace slamnav::odometry::test;

namespace {
MatcherParams paramsFor(const std::string& method) {
  MatcherParams p;
  p.method = method;
  p.max_iterations = 100;
  p.convergence_translation_m = 1e-6;
  p.convergence_rotation_rad = 1e-7;
  p.ndt_cell_m = 0.5;
  return p;
}

struct Case {
  std::string method;
  double tolerance;  // m and rad
};

class MatcherRecovers : public ::testing::TestWithParam<Case> {};

// Truth: the source scan is taken at T_true in the room; the target is the
// dense wall sampling (world frame). From the identity guess the matcher must
// find T_true.
TEST_P(MatcherRecovers, KnownTransformInRoom) {
  const World w = room();
  const MatchTarget target(sampleWalls(w, 0.01), 0.3);
  const auto matcher = makeScanMatcher(paramsFor(GetParam().method));
  for (const common::Pose2& T_true : {common::Pose2(0.3, -0.2, 0.08), common::Pose2(-0.4, 0.25, -0.15),
                                      common::Pose2(0.1, 0.3, 0.2)}) {
    const Points2 src = castScan(w, T_true, 360, 2 * M_PI);
    const MatchResult r = matcher->match(src, target, common::Pose2());
    ASSERT_TRUE(r.success()) << GetParam().method << " " << toString(r.status);
    const double tol = GetParam().tolerance;
    EXPECT_NEAR(r.T_target_source.x, T_true.x, tol) << GetParam().method;
    EXPECT_NEAR(r.T_target_source.y, T_true.y, tol) << GetParam().method;
    EXPECT_NEAR(r.T_target_source.yaw, T_true.yaw, tol) << GetParam().method;
    EXPECT_GT(r.overlap, 0.95);
    EXPECT_LT(r.fitness_m, 0.01);
    EXPECT_EQ(r.degenerate_dims, 0);
    // Information is positive definite and covariance is its inverse.
    EXPECT_GT(r.information.determinant(), 0);
    EXPECT_LT((r.information * r.covariance - Eigen::Matrix3d::Identity()).norm(), 1e-6);
  }
}

// NDT's cell Gaussians blur corners, so alone it reaches a few millimetres;
// the hybrid finishes with point-to-line and meets 1e-3.
INSTANTIATE_TEST_SUITE_P(AllMatchers, MatcherRecovers,
                         ::testing::Values(Case{"icp_point_to_point", 1e-3}, Case{"icp_point_to_line", 1e-3},
                                           Case{"ndt", 5e-3}, Case{"hybrid", 1e-3}),
                         [](const auto& info) { return info.param.method; });

TEST(Matchers, FactoryNamesAndRejectsUnknown) {
  for (const char* m : {"icp_point_to_point", "icp_point_to_line", "ndt", "hybrid"})
    EXPECT_EQ(makeScanMatcher(paramsFor(m))->name(), m);
  EXPECT_THROW(makeScanMatcher(paramsFor("gicp")), std::invalid_argument);
}

TEST(Matchers, EmptyInputsAreTooFewPoints) {
  const MatchTarget target(sampleWalls(room(), 0.05));
  const MatchTarget empty(Points2{});
  for (const char* m : {"icp_point_to_point", "icp_point_to_line", "ndt", "hybrid"}) {
    const auto matcher = makeScanMatcher(paramsFor(m));
    EXPECT_EQ(matcher->match({}, target, {}).status, MatchStatus::TooFewPoints) << m;
    EXPECT_EQ(matcher->match(castScan(room(), {}, 90, M_PI), empty, {}).status, MatchStatus::TooFewPoints) << m;
  }
}

// A guess 10 m away: nothing pairs. No garbage pose with success.
TEST(Matchers, OutsideTheBasinFailsWithAReason) {
  const World w = room();
  const MatchTarget target(sampleWalls(w, 0.02));
  const Points2 src = castScan(w, {}, 360, 2 * M_PI);
  for (const char* m : {"icp_point_to_point", "icp_point_to_line", "ndt", "hybrid"}) {
    const MatchResult r = makeScanMatcher(paramsFor(m))->match(src, target, common::Pose2(30.0, 0.0, 0.0));
    EXPECT_FALSE(r.success()) << m << " " << toString(r.status);
  }
}

// A scan of a different place: it may lock onto some walls, but the gates refuse it.
TEST(Matchers, WrongPlaceIsRejectedByTheGates) {
  const MatchTarget target(sampleWalls(room(), 0.02));
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-4.0, 4.0);
  World clutter;
  for (int i = 0; i < 40; ++i) {
    const Eigen::Vector2d a(u(rng), u(rng));
    clutter.push_back({a, a + Eigen::Vector2d(0.3 * std::cos(u(rng)), 0.3 * std::sin(u(rng)))});
  }
  const Points2 src = castScan(clutter, {}, 360, 2 * M_PI);
  for (const char* m : {"icp_point_to_point", "icp_point_to_line", "ndt", "hybrid"}) {
    const MatchResult r = makeScanMatcher(paramsFor(m))->match(src, target, {});
    EXPECT_FALSE(r.success()) << m << " " << toString(r.status) << " overlap " << r.overlap;
  }
}

// In a featureless corridor the along-corridor direction is degenerate: it is
// reported and kept at the guess, while the lateral offset and yaw are fixed.
TEST(Matchers, CorridorDegeneracyKeepsGuessAlongTheCorridor) {
  const World w = corridor();
  const MatchTarget target(sampleWalls(w, 0.02));
  const common::Pose2 T_true(0.0, 0.2, 0.05);
  const Points2 src = castScan(w, T_true, 360, 2 * M_PI, 10.0);
  const common::Pose2 guess(0.7, 0.0, 0.0);  // 0.7 m wrong along the corridor
  for (const std::string m : {"icp_point_to_line", "hybrid", "ndt"}) {
    const double tol = m == "ndt" ? 2e-2 : 2e-3;  // NDT's cell Gaussians bias it by ~1 cm
    const MatchResult r = makeScanMatcher(paramsFor(m))->match(src, target, guess);
    ASSERT_TRUE(r.success()) << m << " " << toString(r.status);
    EXPECT_EQ(r.degenerate_dims, 1) << m;
    EXPECT_GT(std::abs(r.degenerate_basis(0, 0)), 0.99) << m;  // along body x ~ corridor axis
    EXPECT_NEAR(r.T_target_source.y, T_true.y, tol) << m;
    EXPECT_NEAR(r.T_target_source.yaw, T_true.yaw, tol) << m;
    // Not pulled anywhere along the corridor: within 5 cm of the guess.
    EXPECT_NEAR(r.T_target_source.x, guess.x, 0.05) << m;
  }
}

TEST(Matchers, RoomIsNotDegenerateAndCorridorCovarianceIsLargeAlongIt) {
  const MatcherParams p = paramsFor("icp_point_to_line");
  const MatchTarget room_t(sampleWalls(room(), 0.02));
  const AlignmentQuality q_room = evaluateAlignment(castScan(room(), {}, 360, 2 * M_PI), room_t, {}, p);
  EXPECT_EQ(q_room.degenerate_dims, 0);
  const MatchTarget cor_t(sampleWalls(corridor(), 0.02));
  const AlignmentQuality q_cor = evaluateAlignment(castScan(corridor(), {}, 360, 2 * M_PI, 10.0), cor_t, {}, p);
  EXPECT_EQ(q_cor.degenerate_dims, 1);
  EXPECT_LT(q_cor.information(0, 0), 1e-6 * q_cor.information(1, 1));
}
}  // namespace
