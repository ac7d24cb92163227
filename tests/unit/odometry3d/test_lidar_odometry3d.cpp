// Scan-to-local-map odometry on ray-cast VLP-16 sweeps: tracks a known
// trajectory, keeps the prediction along a corridor, and its map stays bounded.
#include <gtest/gtest.h>

#include "SyntheticScene3.h"
#include "slamnav/odometry3d/Deskew.h"
#include "slamnav/odometry3d/LidarOdometry3D.h"
#include "slamnav/odometry3d/Preprocess3D.h"

using namespace slamnav::odometry3d;
using namespace slamnav::odometry3d::test;

namespace {
Eigen::Isometry3d truthAt(int k) {
  // 0.6 m per sweep (6 m/s) with a gentle left turn and a little roll/pitch wobble.
  const double yaw = 0.8 * k;
  return pose(-10 + 0.6 * k, -2 + 0.01 * k * k, 1.8, 0.5 * std::sin(0.3 * k), 0.4 * std::cos(0.2 * k), yaw);
}
}  // namespace

TEST(LidarOdometry3D, TracksARayCastSequence) {
  const BoxWorld world;
  LidarOdometry3DParams p;
  for (const char* method : {"icp", "hybrid"}) {
    SCOPED_TRACE(method);
    p.matcher.method = method;
    LidarOdometry3D odo(p);
    const Eigen::Isometry3d T0 = truthAt(0);
    double worst = 0;
    for (int k = 0; k < 30; ++k) {
      Cloud3 c = preprocess(scanVlp16(world, truthAt(k), 0.01f), Preprocess3DParams{});
      c.stamp_s = 0.1 * k;
      const auto r = odo.update(c, odo.predictConstantVelocity(c.stamp_s), Matrix6d::Zero());
      EXPECT_TRUE(r.converged) << k << " " << r.termination;
      const Eigen::Isometry3d truth = T0.inverse() * truthAt(k);  // odom = the first pose
      worst = std::max(worst, translationError(r.T_target_source, truth));
      EXPECT_LT(rotationErrorDeg(r.T_target_source, truth), 0.5) << k;
    }
    EXPECT_LT(worst, 0.08);
  }
}

TEST(LidarOdometry3D, CorridorKeepsThePredictionAlongTheAxis) {
  const auto world = corridor(400.f, 0.15f);
  LidarOdometry3DParams p;
  LidarOdometry3D odo(p);
  const Eigen::Isometry3d base = pose(0, 0, 1.5, 0, 0, 0);
  int flagged = 0;
  for (int k = 0; k < 15; ++k) {
    const Eigen::Isometry3d truth = pose(0.5 * k, 0.05 * std::sin(0.5 * k), 0, 0, 0, 1.0 * std::sin(0.3 * k));
    // The wheels/IMU report 0.45 m per sweep (10% short) and drift 3 cm sideways.
    const Eigen::Isometry3d predicted = pose(0.45 * k, 0.05 * std::sin(0.5 * k) + (k > 0 ? 0.03 : 0.0), 0, 0, 0, 1.0 * std::sin(0.3 * k));
    Cloud3 c = observe(world, base * truth, 30.f, 0.005f, unsigned(k + 1));
    c = preprocess(c, Preprocess3DParams{});
    Matrix6d prior = Matrix6d::Zero();
    prior.diagonal() << 100, 100, 100, 1000, 1000, 1000;  // 10 cm, 1.8 deg
    // Sensor frame = base frame here: odom poses are sensor poses relative to `base`.
    const auto r = odo.update(c, predicted, prior);
    ASSERT_TRUE(r.converged) << k << " " << r.termination;
    if (k == 0) continue;
    // Flagged on most sweeps: a few voxels at the 30 m range cut give the x axis 11-15 supporting
    // pairs (threshold 10) now and then; the prior holds x either way.
    flagged += r.degenerate ? 1 : 0;
    if (r.degenerate) {
      EXPECT_GT(std::abs(r.degenerate_basis(0, 0)), 0.99) << k;
    }
    EXPECT_NEAR(r.T_target_source.translation().x(), predicted.translation().x(), 0.02) << k;  // prior held
    EXPECT_NEAR(r.T_target_source.translation().y(), truth.translation().y(), 0.02) << k;      // scan corrected
  }
  EXPECT_GE(flagged, 11);  // of 14
}

TEST(LidarOdometry3D, LocalMapStaysBounded) {
  const auto world = corridor(2000.f, 0.3f);
  LocalMap3DParams p;
  p.radius_m = 30;
  p.max_points = 20000;
  LocalMap3D map(p);
  std::vector<std::size_t> sizes;
  for (int k = 0; k < 150; ++k) {
    const Eigen::Isometry3d T = pose(-900 + 3.0 * k, 0, 1.5, 0, 0, 0);
    map.update(observe(world, T, 40.f), T);
    sizes.push_back(map.size());
    ASSERT_LE(map.size(), p.max_points);
    for (Eigen::Index i = 0; i < map.target().points().cols(); i += 97)
      ASSERT_LT((map.target().points().col(i).cast<double>() - T.translation()).norm(), p.radius_m + 2.0);
  }
  // Flat: the second half of the run holds as many points as the first.
  EXPECT_NEAR(double(sizes[149]), double(sizes[75]), 0.05 * double(sizes[75]));
  // And the hard cap bites when the radius alone would allow more.
  p.radius_m = 1000;
  p.max_points = 5000;
  LocalMap3D capped(p);
  for (int k = 0; k < 30; ++k) {
    const Eigen::Isometry3d T = pose(-900 + 3.0 * k, 0, 1.5, 0, 0, 0);
    capped.update(observe(world, T, 40.f), T);
    ASSERT_LE(capped.size(), 5000u);
  }
  EXPECT_GT(capped.size(), 4000u);
}

TEST(LidarOdometry3D, ThinningUnderTheCapKeepsFarWallsAndTheNearMapWhole) {
  // A long corridor driven 3 m per sweep with a cap the radius alone would exceed: dropping the
  // farthest voxels loses the far walls; thinning them first keeps every voxel near the pose
  // whole and far voxels (with their plane) in the map.
  const auto world = corridor(2000.f, 0.3f);
  LocalMap3DParams p;
  p.radius_m = 1000;
  p.max_points = 8000;
  LocalMap3D drop(p);
  p.thin_points_per_voxel = 3;
  LocalMap3D thin(p);
  Eigen::Isometry3d T;
  for (int k = 0; k < 30; ++k) {
    T = pose(-900 + 3.0 * k, 0, 1.5, 0, 0, 0);
    const Cloud3 c = observe(world, T, 40.f);
    drop.update(c, T);
    thin.update(c, T);
    ASSERT_LE(thin.size(), p.max_points);
  }
  auto farthest = [&](const LocalMap3D& m) {
    double d = 0;
    const Eigen::Matrix3Xf pts = m.target().points();
    for (Eigen::Index i = 0; i < pts.cols(); ++i) d = std::max(d, (pts.col(i).cast<double>() - T.translation()).norm());
    return d;
  };
  auto within = [&](const LocalMap3D& m, double r) {
    std::size_t n = 0;
    const Eigen::Matrix3Xf pts = m.target().points();
    for (Eigen::Index i = 0; i < pts.cols(); ++i) n += (pts.col(i).cast<double>() - T.translation()).norm() < r;
    return n;
  };
  EXPECT_GT(thin.target().voxelCount(), drop.target().voxelCount() * 3 / 2);
  EXPECT_GT(farthest(thin), farthest(drop) + 10.0);
  EXPECT_EQ(within(thin, 10.0), within(drop, 10.0));  // near the pose nothing was thinned
  EXPECT_GT(thin.size(), 7000u);                        // and the cap is used, not undershot
}

TEST(LidarOdometry3D, GuessSearchAfterTroubleRunsOnlyAfterADegenerateOrFailedSweep) {
  // A corridor: every sweep is degenerate along the axis, so after the first registration the
  // search runs; in the room (observable) it never runs after the first sweep.
  const BoxWorld room;
  LidarOdometry3DParams p;
  p.guess_search.yaw_window_deg = 3;
  p.guess_search.translation_window_m = 0.25;
  p.guess_search.min_height_m = 0.3;
  p.guess_search_when = "after_trouble";
  LidarOdometry3D odo(p);
  int searched = 0;
  bool trouble = false;  // what the odometry saw on the sweep before
  for (int k = 0; k < 6; ++k) {
    Cloud3 c = preprocess(scanVlp16(room, truthAt(k), 0.01f), Preprocess3DParams{});
    c.stamp_s = 0.1 * k;
    const auto r = odo.update(c, odo.predictConstantVelocity(c.stamp_s), Matrix6d::Zero());
    ASSERT_TRUE(r.converged) << k;
    const int hyp = odo.lastGuessSearch().hypotheses;
    searched += hyp > 0;
    if (k > 0) {
      EXPECT_EQ(hyp > 0, trouble) << k;  // searched exactly after a troubled sweep
    }
    trouble = !r.converged || r.degenerate || r.termination == termination::kMaxIterations;
  }
  EXPECT_LE(searched, 2);
  const auto world = corridor(400.f, 0.15f);
  LidarOdometry3D corr(p);
  const Eigen::Isometry3d base = pose(0, 0, 1.5, 0, 0, 0);
  searched = 0;
  for (int k = 0; k < 5; ++k) {
    Cloud3 c = preprocess(observe(world, base * pose(0.5 * k, 0, 0, 0, 0, 0), 30.f, 0.005f, unsigned(k + 1)),
                          Preprocess3DParams{});
    c.stamp_s = 0.1 * k;
    const auto r = corr.update(c, corr.predictConstantVelocity(c.stamp_s), Matrix6d::Zero());
    if (k >= 2) searched += corr.lastGuessSearch().hypotheses > 0;
    (void)r;
  }
  EXPECT_EQ(searched, 3);  // every sweep after a degenerate one
}
