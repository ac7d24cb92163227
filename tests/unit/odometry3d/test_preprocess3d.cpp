// Preprocessing: range and voxel filters, the seed's density-adaptive voxel
// rule, ground segmentation, LOAM features and the per-sweep cap by curvature.
#include <gtest/gtest.h>

#include <unordered_set>

#include "SyntheticScene3.h"
#include "slamnav/odometry3d/Preprocess3D.h"
#include "slamnav/odometry3d/Target3D.h"
#include "slamnav/odometry3d/VoxelFilter.h"

using namespace slamnav::odometry3d;
using namespace slamnav::odometry3d::test;

TEST(Preprocess3D, AdaptiveVoxelFollowsTheSeedRule) {
  // 0.5 m * (N / 1e4)^-0.33 (seed 001 §3.1): 0.5 m at 10k points, smaller when denser.
  auto s = [](std::size_t n) { return adaptiveVoxelSize(n, 0.5, 1e4, 0.33, 0.01, 10.0); };
  EXPECT_NEAR(s(10000), 0.5, 1e-12);
  EXPECT_NEAR(s(28000), 0.5 * std::pow(2.8, -0.33), 1e-12);  // a VLP-16 sweep: ~0.36 m
  EXPECT_NEAR(s(28000), 0.356, 0.001);
  EXPECT_NEAR(s(1000), 0.5 * std::pow(0.1, -0.33), 1e-12);   // sparse: ~1.07 m
  for (std::size_t n = 100; n < 1000000; n *= 3) EXPECT_GT(s(n), s(n * 3));  // sparser -> larger
  EXPECT_DOUBLE_EQ(adaptiveVoxelSize(10, 0.5, 1e4, 0.33, 0.2, 1.5), 1.5);       // clamped
  EXPECT_DOUBLE_EQ(adaptiveVoxelSize(10000000, 0.5, 1e4, 0.33, 0.2, 1.5), 0.2);
}

TEST(Preprocess3D, PreprocessUsesTheAdaptiveVoxelOfTheSweep) {
  const Cloud3 sweep = scanVlp16(BoxWorld{}, pose(0, 0, 1.8, 0, 0, 0));
  Preprocess3DParams p;
  p.min_range_m = 0.5;
  PreprocessStats st;
  const Cloud3 out = preprocess(sweep, p, st);
  EXPECT_EQ(st.input, sweep.size());
  EXPECT_NEAR(st.voxel_m, adaptiveVoxelSize(st.in_range, 0.5, 1e4, 0.33, 0.2, 1.5), 1e-12);
  EXPECT_LT(out.size(), sweep.size() / 3);
  // One point per voxel of that size, with its time and ring kept.
  std::unordered_set<VoxelKey, VoxelKeyHash> keys;
  for (Eigen::Index i = 0; i < out.xyz.cols(); ++i) {
    const Eigen::Vector3f q = out.xyz.col(i) / float(st.voxel_m);
    EXPECT_TRUE(keys.insert({int(std::floor(q.x())), int(std::floor(q.y())), int(std::floor(q.z()))}).second);
  }
  EXPECT_EQ(out.time_s.size(), out.size());
  EXPECT_EQ(out.ring.size(), out.size());
}

TEST(Preprocess3D, RangeFilterDropsNearFarAndNonFinite) {
  Cloud3 c;
  c.xyz.resize(3, 4);
  c.xyz << 0.5f, 5.f, 150.f, NAN, 0.f, 0.f, 0.f, 0.f, 0.f, 0.f, 0.f, 0.f;
  c.ring = {1, 2, 3, 4};
  const Cloud3 r = rangeFilter(c, 1.0, 100.0);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r.xyz(0, 0), 5.f);
  EXPECT_EQ(r.ring[0], 2);
}

TEST(Preprocess3D, GroundSegmentationFindsTheFloor) {
  const Cloud3 sweep = scanVlp16(BoxWorld{}, pose(0, 0, 1.8, 0, 0, 0));
  GroundParams g;
  g.sensor_height_m = 1.8;
  const GroundSplit s = segmentGround(sweep, g);
  ASSERT_TRUE(s.found);
  EXPECT_NEAR(s.plane(2), 1.0, 1e-3);
  EXPECT_NEAR(s.plane(3), 1.8, 0.02);
  EXPECT_GT(s.ground.size(), sweep.size() / 5);  // the 8 lower rings mostly hit the floor
  // Ground = within distance_m of the fitted plane (wall feet included), so within
  // that plus the fit's error of the true floor; non-ground points are off the floor.
  for (int i : s.ground) EXPECT_NEAR(sweep.xyz(2, i), -1.8, g.distance_m + 0.02);
  for (int i : s.non_ground) EXPECT_GT(std::abs(sweep.xyz(2, i) + 1.8), g.distance_m - 0.02);
  EXPECT_EQ(s.ground.size() + s.non_ground.size(), sweep.size());
}

TEST(Preprocess3D, GroundModes) {
  const Cloud3 sweep = scanVlp16(BoxWorld{}, pose(0, 0, 1.8, 0, 0, 0));
  Preprocess3DParams p;
  p.ground = "remove";
  PreprocessStats st;
  const Cloud3 removed = preprocess(sweep, p, st);
  for (Eigen::Index i = 0; i < removed.xyz.cols(); ++i) EXPECT_GT(removed.xyz(2, i), -1.8f + 0.1f);
  p.ground = "thin";
  const Cloud3 thinned = preprocess(sweep, p);
  EXPECT_GT(thinned.size(), removed.size());
  EXPECT_GT(st.ground, 0u);
}

TEST(Preprocess3D, CapByCurvatureKeepsTheExtremes) {
  const std::vector<float> curv = {0.5f, 0.1f, 0.9f, 0.3f, 0.7f};
  EXPECT_EQ(capByCurvature({0, 1, 2, 3, 4}, curv, 2, true), (std::vector<int>{2, 4}));
  EXPECT_EQ(capByCurvature({0, 1, 2, 3, 4}, curv, 2, false), (std::vector<int>{1, 3}));
  EXPECT_EQ(capByCurvature({0, 1}, curv, 10, true), (std::vector<int>{0, 1}));
}

TEST(Preprocess3D, LoamFeaturesFindBoxEdgesAndRespectTheCap) {
  const Cloud3 sweep = scanVlp16(BoxWorld{}, pose(0, 0, 1.8, 0, 0, 0));
  FeatureParams fp;
  fp.max_edges_per_sweep = 1000000;
  fp.max_planar_per_sweep = 1000000;
  const Features all = extractFeatures(sweep, fp);
  ASSERT_GT(all.edges.size(), 20u);
  ASSERT_GT(all.planar.size(), 200u);
  for (int i : all.edges) EXPECT_GT(all.curvature[i], fp.edge_threshold);
  for (int i : all.planar) EXPECT_LT(all.curvature[i], fp.planar_threshold);
  // The seed's cap: at most N edges per sweep, and they are the N sharpest.
  fp.max_edges_per_sweep = 20;
  fp.max_planar_per_sweep = 100;
  const Features capped = extractFeatures(sweep, fp);
  ASSERT_EQ(capped.edges.size(), 20u);
  ASSERT_EQ(capped.planar.size(), 100u);
  std::vector<float> sharpest;
  for (int i : all.edges) sharpest.push_back(all.curvature[i]);
  std::sort(sharpest.rbegin(), sharpest.rend());
  for (std::size_t k = 0; k < 20; ++k) EXPECT_FLOAT_EQ(capped.curvature[capped.edges[k]], sharpest[k]);
  // Edges sit on vertical box corners or wall corners: their neighbourhood is not planar.
  Preprocess3DParams p;
  p.features = "loam";
  p.voxel = "none";
  p.feature_params = fp;
  PreprocessStats st;
  EXPECT_EQ(preprocess(sweep, p, st).size(), 120u);
  Cloud3 noring = sweep;
  noring.ring.clear();
  EXPECT_THROW(extractFeatures(noring, fp), std::invalid_argument);
}
