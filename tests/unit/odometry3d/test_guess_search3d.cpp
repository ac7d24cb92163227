// The wide-basin start of scan-to-map registration: a yaw / x / y correlative
// search around the guess finds a fast turn that the guess missed by 9 deg,
// stays put when the guess is right, and is a no-op when switched off.
#include <gtest/gtest.h>

#include "SyntheticScene3.h"
#include "slamnav/odometry3d/GuessSearch3D.h"
#include "slamnav/odometry3d/Preprocess3D.h"

using namespace slamnav::odometry3d;
using namespace slamnav::odometry3d::test;

namespace {
struct Scene {
  Target3D map;
  Cloud3 sweep;            ///< base frame
  Eigen::Isometry3d truth;  ///< T_map_base of the sweep
};
Scene makeScene() {
  const BoxWorld world;
  Target3DParams tp;
  Scene s{Target3D(tp), {}, pose(0.6, 0.1, 1.8, 0, 0, 9.0)};
  for (int k = 0; k < 3; ++k)
    s.map.insert(preprocess(scanVlp16(world, pose(-0.2 * k, 0, 1.8, 0, 0, 0), 0.01f), Preprocess3DParams{}).xyz);
  s.sweep = preprocess(scanVlp16(world, s.truth, 0.01f), Preprocess3DParams{});
  return s;
}
GuessSearch3DParams searchParams() {
  GuessSearch3DParams p;
  p.yaw_window_deg = 12;
  p.translation_window_m = 0.5;
  p.min_height_m = 0.3;  // the ray-cast room's floor is at the sensor height - 1.8 m
  return p;
}
}  // namespace

TEST(GuessSearch3D, FindsATurnTheGuessMissed) {
  const Scene s = makeScene();
  const Eigen::Isometry3d guess = pose(0.6, 0.1, 1.8, 0, 0, 0);  // the turn missed: 9 deg off
  const GuessSearch3DResult r = searchGuess3D(s.sweep, s.map, guess, searchParams());
  EXPECT_TRUE(r.moved);
  EXPECT_GT(r.score, r.guess_score);
  EXPECT_EQ(r.hypotheses, 17 * 5 * 5);
  EXPECT_LT(rotationErrorDeg(r.T_target_source, s.truth), 1.0);  // within the 1.5 deg step
  EXPECT_LT(translationError(r.T_target_source, s.truth), 0.3);  // within one 0.25 m step
}

TEST(GuessSearch3D, KeepsAGoodGuessAndIsANoOpWhenOff) {
  const Scene s = makeScene();
  const GuessSearch3DResult good = searchGuess3D(s.sweep, s.map, s.truth, searchParams());
  EXPECT_FALSE(good.moved);
  EXPECT_LT(translationError(good.T_target_source, s.truth), 1e-9);
  const Eigen::Isometry3d guess = pose(0.6, 0.1, 1.8, 0, 0, 0);
  const GuessSearch3DResult off = searchGuess3D(s.sweep, s.map, guess, GuessSearch3DParams{});
  EXPECT_FALSE(off.moved);
  EXPECT_EQ(off.hypotheses, 0);
  EXPECT_LT(translationError(off.T_target_source, guess), 1e-12);
}
