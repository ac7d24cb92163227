// The corridor fix on unit cases: an odometry edge's information has its
// degenerate directions (the registration kept its prediction there) replaced
// by a weak std (EdgeInformation.h replaceDegenerateDirections), rotated into
// the edge's residual frame, and the wheel odometry buffer gives the planar
// increment that carries those directions in the graph.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>

#include "slamnav/slam3d/EdgeInformation.h"
#include "slamnav/slam3d/KeyframeGraph3D.h"
#include "slamnav/slam3d/WheelOdometryBuffer.h"

using namespace slamnav;
using namespace slamnav::slam3d;

namespace {
using V6 = Eigen::Matrix<double, 6, 1>;
double along(const Matrix6d& I, const V6& d) { return d.dot(I * d); }
}  // namespace

TEST(DegenerateDirections, TranslationAlongTheCorridorAxisIsFreed) {
  // The floor-sized information of a corridor sweep: sharp everywhere (1 cm / 1 mrad).
  V6 diag;
  diag << 1e4, 1e4, 1e4, 1e6, 1e6, 1e6;
  Matrix6d I = diag.asDiagonal();
  I(0, 4) = I(4, 0) = 5e4;  // some coupling of x with pitch, as a real Hessian has
  Matrix6d basis = Matrix6d::Zero();
  basis(0, 0) = 1.0;  // x translation (scaled tangent)
  const Matrix6d J = replaceDegenerateDirections(I, basis, 1, 10.0, 1.0);
  V6 x = V6::Zero();
  x(0) = 1.0;
  EXPECT_NEAR(along(J, x), 1.0, 1e-9);  // 1 / (1 m)^2, not the floor's 1e4
  EXPECT_NEAR(J(0, 4), 0.0, 1e-9);      // no coupling left to the observed directions
  for (int i = 1; i < 6; ++i) EXPECT_NEAR(J(i, i), I(i, i), 1e-6 * I(i, i)) << i;
  EXPECT_LT((J - J.transpose()).norm(), 1e-9);
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<Matrix6d>(J).eigenvalues().minCoeff(), 0.0);
  // No degenerate direction: unchanged.
  EXPECT_LT((replaceDegenerateDirections(I, basis, 0, 10.0, 1.0) - I).norm(), 1e-12);
}

TEST(DegenerateDirections, MixedDirectionUsesTheScaledTangent) {
  // A direction mixing y translation and yaw in the scaled tangent (rotation x RMS radius L).
  const double L = 20.0;
  Matrix6d I = Matrix6d::Identity() * 1e4;
  I.bottomRightCorner<3, 3>() *= 100.0;
  V6 u = V6::Zero();
  u(1) = std::sqrt(0.5);
  u(5) = std::sqrt(0.5);
  Matrix6d basis = Matrix6d::Zero();
  basis.col(0) = u;
  const Matrix6d J = replaceDegenerateDirections(I, basis, 1, L, 0.5);
  V6 d = u;  // the tangent direction: rotation part divided by L
  d(5) /= L;
  EXPECT_NEAR(along(J, d), 1.0 / 0.25, 1e-6);
  // Orthogonal in the scaled metric: y and yaw the other way keep their information.
  V6 w = V6::Zero();
  w(1) = std::sqrt(0.5);
  w(5) = -std::sqrt(0.5) / L;
  EXPECT_NEAR(along(J, w), along(I, w), 1e-6 * along(I, w));
}

TEST(DegenerateDirections, EdgeFrameRotatesTheTranslationBlock) {
  // Information along the base x of pose b; the edge a -> b turned 90 deg: it is a's y.
  Matrix6d I = Matrix6d::Identity();
  I(0, 0) = 100.0;
  const Eigen::Matrix3d R = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Matrix6d E = informationInEdgeFrame(I, R);
  EXPECT_NEAR(E(1, 1), 100.0, 1e-9);
  EXPECT_NEAR(E(0, 0), 1.0, 1e-9);
  EXPECT_NEAR(E(3, 3), 1.0, 1e-9);
}

TEST(WheelOdometryBuffer, IncrementInTheBaseFrameInterpolated) {
  WheelOdometryBuffer w(0.2);
  // Driving along the odometry frame's y axis (yaw 90 deg) at 2 m/s, readings at 50 Hz.
  for (int i = 0; i <= 100; ++i) EXPECT_FALSE(w.add(0.02 * i, common::Pose2(0.0, 0.04 * i, M_PI / 2)).has_value());
  const auto inc = w.increment(0.31, 1.51);
  ASSERT_TRUE(inc.has_value());
  EXPECT_NEAR(inc->x, 2.4, 1e-9);  // forward in the base frame
  EXPECT_NEAR(inc->y, 0.0, 1e-9);
  EXPECT_NEAR(inc->yaw, 0.0, 1e-12);
  EXPECT_FALSE(w.increment(1.5, 2.5).has_value());  // beyond the last reading
  EXPECT_TRUE(w.add(1.0, common::Pose2()).has_value());  // not after the previous one: dropped
  EXPECT_EQ(w.dropped(), 1u);
}

TEST(WheelOdometryBuffer, NoIncrementAcrossAGap) {
  WheelOdometryBuffer w(0.2);
  w.add(0.0, common::Pose2(0, 0, 0));
  w.add(0.1, common::Pose2(0.2, 0, 0));
  w.add(1.1, common::Pose2(2.2, 0, 0));  // 1 s gap
  w.add(1.2, common::Pose2(2.4, 0, 0));
  EXPECT_TRUE(w.increment(0.0, 0.1).has_value());
  EXPECT_FALSE(w.increment(0.05, 1.15).has_value());
  EXPECT_FALSE(w.increment(0.5, 0.6).has_value());
}

TEST(DegenerateDirections, WheelFactorCarriesTheFreedAxis) {
  // Three keyframes in a corridor: lidar edges free along x (replaced information), wheel factors
  // say 1 m per edge; the solved chain advances 1 m per keyframe (without the wheels it would
  // follow the lidar's kept prediction, here 0).
  KeyframeGraph3DParams p;
  KeyframeGraph3D g(p);
  Matrix6d basis = Matrix6d::Zero();
  basis(0, 0) = 1.0;
  const Matrix6d info = replaceDegenerateDirections(Matrix6d::Identity() * 1e4, basis, 1, 10.0, 1.0);
  g.addKeyframe(0.0, Eigen::Isometry3d::Identity(), Eigen::Isometry3d::Identity(), info, std::nullopt,
                Eigen::Vector3d::Zero());
  for (int k = 1; k <= 2; ++k) {
    g.addKeyframe(double(k), Eigen::Isometry3d::Identity(), Eigen::Isometry3d::Identity(), info, std::nullopt,
                  Eigen::Vector3d::Zero());
    g.addPlanarOdometry(std::size_t(k - 1), std::size_t(k), Eigen::Vector2d(1.0, 0.0),
                        Eigen::Vector2d(1.0 / (0.02 * 0.02), 1.0 / (0.02 * 0.02)).asDiagonal());
  }
  backend::OptimizerParams op;
  g.finalSolve(op);
  EXPECT_NEAR(g.pose(2).translation().x(), 2.0, 0.01);
  EXPECT_NEAR(g.pose(2).translation().y(), 0.0, 1e-3);
  EXPECT_EQ(g.counts().wheel, 2u);
}
