// Final per-scan refinement: a scan between keyframes whose interpolated pose
// is a few centimetres off is pulled onto the submap; a keyframe scan keeps
// its solved graph pose; a correction beyond the gates leaves the pose as it was.
#include <gtest/gtest.h>

#include <cmath>

#include "../odometry/SyntheticWorld.h"
#include "slamnav/odometry/ScanMatcher.h"
#include "slamnav/slam/ScanRefinement.h"

using namespace slamnav;
using namespace slamnav::slam;
using common::Pose2;
using odometry::Points2;

namespace {
struct Scene {
  std::vector<Points2> kf_points;
  std::vector<Pose2> T_map_kf;
  std::vector<Points2> scan_points;
  std::vector<Pose2> T_true;
};

// Three keyframes in the synthetic room and three scans between them.
Scene scene() {
  const auto w = odometry::test::room();
  Scene s;
  for (const Pose2& T : {Pose2(-2.0, -1.0, 0.1), Pose2(-1.0, -0.8, 0.15), Pose2(0.0, -0.6, 0.2)}) {
    s.T_map_kf.push_back(T);
    s.kf_points.push_back(odometry::test::castScan(w, T, 720, 2 * M_PI));
  }
  for (const Pose2& T : {Pose2(-1.5, -0.9, 0.12), Pose2(-1.0, -0.8, 0.15), Pose2(-0.5, -0.7, 0.18)}) {
    s.T_true.push_back(T);
    s.scan_points.push_back(odometry::test::castScan(w, T, 360, 2 * M_PI));
  }
  return s;
}
}  // namespace

TEST(ScanRefinement, PullsInterpolatedScansOntoTheMapAndLeavesKeyframes) {
  const Scene s = scene();
  SubmapCache submaps(1, 0.02, 0.3);
  const auto matcher = odometry::makeScanMatcher(odometry::MatcherParams{});
  const Pose2 off(0.04, -0.03, 0.01);  // interpolation error
  std::vector<Pose2> poses;
  for (const auto& T : s.T_true) poses.push_back(T * off);
  const std::vector<std::size_t> scan_kf = {0, 1, 1};
  const std::vector<char> is_kf = {0, 1, 0};  // the middle scan is keyframe 1
  const RefinementStats st =
      refineScanPoses(poses, s.scan_points, scan_kf, is_kf, s.kf_points, s.T_map_kf, submaps, *matcher, RefinementParams{});
  EXPECT_EQ(st.refined, 2u);
  EXPECT_EQ(st.keyframes, 1u);
  for (std::size_t i : {0u, 2u}) {
    const Pose2 e = s.T_true[i].inverse() * poses[i];
    EXPECT_LT(std::hypot(e.x, e.y), 0.005) << i;
    EXPECT_LT(std::abs(e.yaw), 0.002) << i;
  }
  // The keyframe scan is untouched, even though it is off.
  const Pose2 k = s.T_true[1] * off;
  EXPECT_EQ(poses[1].x, k.x);
  EXPECT_EQ(poses[1].y, k.y);
  EXPECT_EQ(poses[1].yaw, k.yaw);
}

TEST(ScanRefinement, CorrectionBeyondTheGateKeepsTheInterpolatedPose) {
  const Scene s = scene();
  SubmapCache submaps(1, 0.02, 0.3);
  const auto matcher = odometry::makeScanMatcher(odometry::MatcherParams{});
  RefinementParams p;
  p.max_correction_m = 0.02;  // the 5 cm error below exceeds it
  const Pose2 off(0.05, 0.0, 0.0);
  std::vector<Pose2> poses = {s.T_true[0] * off};
  const RefinementStats st = refineScanPoses(poses, {s.scan_points[0]}, {0}, {0}, s.kf_points, s.T_map_kf, submaps,
                                             *matcher, p);
  EXPECT_EQ(st.refined, 0u);
  EXPECT_EQ(st.kept, 1u);
  const Pose2 e = s.T_true[0] * off;
  EXPECT_EQ(poses[0].x, e.x);
  EXPECT_EQ(poses[0].y, e.y);
  EXPECT_EQ(poses[0].yaw, e.yaw);
}
