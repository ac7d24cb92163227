// Loop verification after a long excursion: the estimate can be further from the
// truth than the wide search's fixed window ([loop_search] linear_window_m = 2 m;
// radish/aces' first return to its start needs 2.3-2.9 m). With [loop_closure]
// wide_search_sigma_windows the window grows with the position uncertainty.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "../odometry/SyntheticWorld.h"
#include "slamnav/odometry/CorrelativeMatcher.h"
#include "slamnav/slam/LoopClosure.h"
#include "slamnav/slam/SubmapCache.h"

using namespace slamnav;

namespace {
slam::LoopDecision verifyDisplaced(double sigma_windows, double offset_m, double sigma_m) {
  const auto world = odometry::test::room();
  const std::vector<odometry::Points2> kf_points{odometry::test::castScan(world, common::Pose2(), 720, 2 * M_PI)};
  const std::vector<common::Pose2> kf_poses{common::Pose2()};
  slam::SubmapCache cache(0, 0.05, 0.5);
  const auto submap = cache.get(kf_points, kf_poses, 0);
  const common::Pose2 truth(0.5, 0.3, 5.0 * M_PI / 180.0);
  const odometry::Points2 current = odometry::test::castScan(world, truth, 720, 2 * M_PI);
  odometry::MatcherParams mp;
  mp.max_iterations = 50;
  mp.max_correction_m = 3.0;
  const auto matcher = odometry::makeScanMatcher(mp);
  odometry::WideSearchParams wp;
  wp.resolution_m = 0.1;
  const odometry::CorrelativeMatcher wide(wp, mp);
  slam::LoopClosureParams p;
  p.wide_search_sigma_windows = sigma_windows;
  const common::Pose2 estimate(truth.x + offset_m, truth.y, truth.yaw);  // the drift since the candidate
  return slam::verifyLoop(current, *submap, common::Pose2(), estimate, 100.0, sigma_m, *matcher, &wide, p);
}
bool recovers(const slam::LoopDecision& d) {
  const common::Pose2 e = common::between(common::Pose2(0.5, 0.3, 5.0 * M_PI / 180.0), d.T_cand_cur);
  return d.accepted && std::hypot(e.x, e.y) < 0.05 && std::abs(e.yaw) < 0.5 * M_PI / 180.0;
}
}  // namespace

TEST(WideSearchWindow, GrowsWithTheUncertaintyToReachALargeDrift) {
  // 3.2 m of drift, position sigma 4 m: the fixed +-2 m window cannot reach the truth ...
  const slam::LoopDecision fixed = verifyDisplaced(0.0, 3.2, 4.0);
  EXPECT_FALSE(recovers(fixed)) << fixed.reason;
  // ... one sigma (4 m, under wide_search_max_window_m = 6) does.
  const slam::LoopDecision grown = verifyDisplaced(1.0, 3.2, 4.0);
  EXPECT_TRUE(recovers(grown)) << grown.reason << " " << grown.T_cand_cur.x << " " << grown.T_cand_cur.y;
  EXPECT_NE(grown.reason.find("wide search"), std::string::npos) << grown.reason;
  std::printf("3.2 m drift: fixed window: %s (%.2f, %.2f); grown: %s\n", fixed.reason.c_str(), fixed.T_cand_cur.x,
              fixed.T_cand_cur.y, grown.reason.c_str());
  // Within the fixed window both agree; a small sigma never shrinks the window below it.
  EXPECT_TRUE(recovers(verifyDisplaced(0.0, 1.5, 0.5)));
  EXPECT_TRUE(recovers(verifyDisplaced(1.0, 1.5, 0.5)));
}
