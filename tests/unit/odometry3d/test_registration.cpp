// NDT, point-to-plane ICP and the hybrid recover known 3D transforms on a
// structured synthetic yard, fail with a typed termination outside their basin,
// and keep the guess along the free axis of a corridor.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "SyntheticScene3.h"
#include "slamnav/odometry3d/Registration3D.h"
#include "slamnav/odometry3d/VoxelFilter.h"

using namespace slamnav::odometry3d;
using namespace slamnav::odometry3d::test;

namespace {
const char* kMethods[] = {"ndt", "icp", "hybrid"};

Matcher3DParams paramsFor(const std::string& method) {
  Matcher3DParams p;
  p.method = method;
  p.max_iterations = 50;
  p.ndt_max_iterations = 50;
  return p;
}

struct Case {
  Target3D target;
  Cloud3 source;
};
/// Target: the yard seen from (0, 0, 1.8); source: a differently sampled yard seen from T_true.
Case yardCase(const Eigen::Isometry3d& T_true, float noise = 0.01f) {
  const Eigen::Isometry3d sensor = pose(0, 0, 1.8, 0, 0, 0);
  const Cloud3 t = observe(yard(0.15f), sensor, 40.f, noise, 1);
  Cloud3 s = observe(yard(0.15f, 0.5f), sensor * T_true, 40.f, noise, 2);
  return {Target3D(t.xyz, Target3DParams{}), voxelDownsample(s, 0.4)};
}
}  // namespace

TEST(Registration3D, RecoversKnownTransform) {
  const Eigen::Isometry3d T_true = pose(0.2, -0.15, 0.05, 0.5, -0.75, 3.0);
  const Case c = yardCase(T_true);
  for (const char* m : kMethods) {
    SCOPED_TRACE(m);
    const Registration3DResult r = makeRegistration3D(paramsFor(m))->align(c.source, c.target, Eigen::Isometry3d::Identity());
    EXPECT_TRUE(r.converged) << r.termination;
    EXPECT_EQ(r.termination, termination::kConverged);
    EXPECT_LT(translationError(r.T_target_source, T_true), 0.01);
    EXPECT_LT(rotationErrorDeg(r.T_target_source, T_true), 0.05);
    EXPECT_GT(r.overlap, 0.95);
    // As good a fit as the true pose (pairs without a normal count their full distance).
    EXPECT_LT(r.fitness_m, evaluateAlignment3D(c.source, c.target, T_true, paramsFor(m)).fitness_m + 0.002);
    EXPECT_FALSE(r.degenerate);
    // Information: positive definite, every direction well constrained.
    Eigen::SelfAdjointEigenSolver<Matrix6d> es(r.information);
    EXPECT_GT(es.eigenvalues()(0), 1.0);
  }
}

TEST(Registration3D, IcpAndHybridHaveTheWiderBasin) {
  // 0.5 m and 6 deg: beyond our NDT's basin with 1 m cells (it ends ~16 cm off),
  // inside ICP's with a 1 m pairing distance; the hybrid's ICP stage recovers it.
  const Eigen::Isometry3d T_true = pose(0.4, -0.3, 0.1, 1.0, -1.5, 6.0);
  const Case c = yardCase(T_true);
  for (const char* m : {"icp", "hybrid"}) {
    SCOPED_TRACE(m);
    const Registration3DResult r = makeRegistration3D(paramsFor(m))->align(c.source, c.target, Eigen::Isometry3d::Identity());
    EXPECT_TRUE(r.converged) << r.termination;
    EXPECT_LT(translationError(r.T_target_source, T_true), 0.01);
    EXPECT_LT(rotationErrorDeg(r.T_target_source, T_true), 0.05);
  }
}

TEST(Registration3D, FailsWithTypedTerminationOutsideBasin) {
  const Eigen::Isometry3d T_true = pose(4.0, 3.0, 0.0, 0, 0, 60.0);
  const Case c = yardCase(T_true);
  for (const char* m : kMethods) {
    SCOPED_TRACE(m);
    const Registration3DResult r = makeRegistration3D(paramsFor(m))->align(c.source, c.target, Eigen::Isometry3d::Identity());
    EXPECT_FALSE(r.converged) << "claimed success " << r.T_target_source.translation().transpose();
    EXPECT_FALSE(r.termination.empty());
    EXPECT_NE(r.termination, termination::kConverged);
    EXPECT_NE(r.termination, termination::kMaxIterations);
  }
}

TEST(Registration3D, TooFewPoints) {
  const Case c = yardCase(Eigen::Isometry3d::Identity());
  Cloud3 tiny;
  tiny.xyz = c.source.xyz.leftCols(10);
  for (const char* m : kMethods) {
    const auto r = makeRegistration3D(paramsFor(m))->align(tiny, c.target, Eigen::Isometry3d::Identity());
    EXPECT_FALSE(r.converged);
    EXPECT_EQ(r.termination, termination::kTooFewPoints);
  }
  const auto r = makeRegistration3D(paramsFor("icp"))->align(c.source, Target3D(), Eigen::Isometry3d::Identity());
  EXPECT_EQ(r.termination, termination::kTooFewPoints);
}

TEST(Registration3D, CorridorIsDegenerateAndKeepsTheGuessAlongIt) {
  // Truth: 0.5 m along the corridor (unobservable) and 0.15 m across it.
  const Eigen::Isometry3d T_true = pose(0.5, 0.15, 0.0, 0, 0, 2.0);
  const Eigen::Isometry3d sensor = pose(0, 0, 1.5, 0, 0, 0);
  const Cloud3 t = observe(corridor(200.f, 0.15f), sensor, 30.f, 0.005f, 1);
  const Cloud3 s = voxelDownsample(observe(corridor(200.f, 0.15f, 0.5f), sensor * T_true, 30.f, 0.005f, 2), 0.4);
  const Target3D target(t.xyz, Target3DParams{});
  const Eigen::Isometry3d guess = pose(0.2, 0.0, 0.0, 0, 0, 0);  // e.g. the IMU says 0.2 m
  for (const char* m : kMethods) {
    SCOPED_TRACE(m);
    const auto r = makeRegistration3D(paramsFor(m))->align(s, target, guess);
    EXPECT_TRUE(r.converged) << r.termination;
    EXPECT_TRUE(r.degenerate);
    EXPECT_EQ(r.degenerate_dims, 1);
    // The free direction is translation along x.
    EXPECT_GT(std::abs(r.degenerate_basis(0, 0)), 0.99);
    // Along it the guess holds; across it the scan wins.
    EXPECT_NEAR(r.T_target_source.translation().x(), 0.2, 0.02);
    EXPECT_NEAR(r.T_target_source.translation().y(), 0.15, 0.02);
    EXPECT_LT(std::abs(Eigen::AngleAxisd(r.T_target_source.rotation().transpose() * T_true.rotation()).angle()),
              0.4 * M_PI / 180);  // ICP with voxel planes: 0.30 deg
  }
}

TEST(Registration3D, FactoryRejectsUnknownMethod) {
  Matcher3DParams p;
  p.method = "gicp";
  EXPECT_THROW(makeRegistration3D(p), std::invalid_argument);
}

TEST(Target3D, VoxelPlanesAreTheFloorAndValidateTheirKey) {
  // normal_neighbours = 0: every point takes its voxel's plane (all points offered to it).
  Target3DParams planes;
  planes.normal_neighbours = 0;
  planes.normal_max_planarity = 0.05;
  const Target3D t(toMatrix(yard(0.15f)), planes);
  int floor_pairs = 0;
  for (float x = -8.f; x <= 8.f; x += 0.7f) {
    const auto nb = t.nearest(Eigen::Vector3f(x, 0.3f, 0.03f), 0.5f);
    ASSERT_TRUE(nb);
    if (std::abs(nb->point.z()) > 0.01f || !nb->has_normal) continue;
    ++floor_pairs;
    EXPECT_GT(std::abs(nb->normal.z()), 0.999f) << x;
  }
  EXPECT_GT(floor_pairs, 15);
  Target3DParams bad;
  bad.normal_neighbours = 2;  // 0 or >= 3
  EXPECT_THROW(bad.validate(), slamnav::config::InvalidParam);
}
