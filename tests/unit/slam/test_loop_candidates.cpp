#include <gtest/gtest.h>

#include "slamnav/slam/LoopCandidates.h"

using namespace slamnav::slam;
using slamnav::common::Pose2;

namespace {
// A square loop of side 10 m with a keyframe every metre, ending near the start.
std::vector<KeyframeSummary> squareLoop() {
  std::vector<KeyframeSummary> k;
  double path = 0;
  Pose2 p;
  for (int side = 0; side < 4; ++side)
    for (int i = 0; i < 10; ++i) {
      k.push_back({p, path, Eigen::Matrix2d::Zero()});
      p = p * Pose2(1.0, 0, i == 9 ? M_PI / 2 : 0);
      path += 1.0;
    }
  k.push_back({Pose2(0.3, 0.2, 0), path, Eigen::Matrix2d::Zero()});
  return k;
}
}  // namespace

TEST(LoopCandidates, FindsTheRevisitNotTheRecentChain) {
  auto k = squareLoop();
  LoopCandidateParams p;
  const auto c = findLoopCandidates(k, k.size() - 1, p);
  ASSERT_FALSE(c.empty());
  EXPECT_EQ(c.front().keyframe, 0u);
  for (const auto& x : c) EXPECT_GE(k.back().path_m - k[x.keyframe].path_m, p.min_travel_m);
}

TEST(LoopCandidates, UncertaintyWidensTheGate) {
  auto k = squareLoop();
  k.back().T_map_kf = Pose2(0, 7.0, 0);  // drifted 7 m away from the start
  LoopCandidateParams p;
  p.search_radius_m = 2.0;
  p.max_candidates = 50;
  p.min_index_spacing = 1;
  const auto tight = findLoopCandidates(k, k.size() - 1, p);
  for (const auto& c : tight) EXPECT_LE(c.distance_m, 2.0);
  k.back().cov_xy = Eigen::Matrix2d::Identity() * 2.0;  // sigma = 2 m
  const auto wide = findLoopCandidates(k, k.size() - 1, p);
  EXPECT_GT(wide.size(), tight.size());
  for (const auto& c : wide) EXPECT_NEAR(c.gate_m, 2.0 + 3.0 * 2.0, 1e-9);
}

TEST(LoopCandidates, SpreadsPicksAndCapsThem) {
  auto k = squareLoop();
  LoopCandidateParams p;
  p.search_radius_m = 3.0;
  p.max_candidates = 2;
  p.min_index_spacing = 3;
  const auto c = findLoopCandidates(k, k.size() - 1, p);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_GE(std::abs(static_cast<int>(c[0].keyframe) - static_cast<int>(c[1].keyframe)), 3);
}
