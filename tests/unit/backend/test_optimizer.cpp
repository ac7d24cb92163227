// Batch optimiser: exact optima of consistent loops, robust kernels against a
// false loop closure, initialisation where plain LM fails, marginals, bad input.
#include <gtest/gtest.h>

#include "TestGraphs.h"
#include "slamnav/backend/Gauge.h"
#include "slamnav/backend/Initialization.h"
#include "slamnav/backend/Marginals.h"
#include "slamnav/backend/Optimizer.h"
#include "slamnav/backend/PoseGraphSolver.h"

namespace slamnav::backend {
namespace {

double maxPoseError2(const std::vector<Variable>& v, const std::vector<Eigen::Vector3d>& gt) {
  double e = 0;
  for (std::size_t i = 0; i < gt.size(); ++i) e = std::max(e, (v[i].se2.head<2>() - gt[i].head<2>()).norm());
  return e;
}

TEST(Optimizer, ConsistentPlanarLoopReachesZeroChi2) {
  const auto gt = testing::circle2(30, 5.0);
  const PoseGraph g = testing::loopGraph2(gt, 0.1);
  ASSERT_GT(g.chi2(), 10.0);
  for (const char* algo : {"levenberg_marquardt", "gauss_newton"}) {
    OptimizerParams p;
    p.algorithm = algo;
    const OptimizeResult r = optimize(g, p);
    EXPECT_TRUE(converged(r.termination)) << algo << " " << terminationName(r.termination);
    EXPECT_LT(r.final_chi2, 1e-10) << algo;
    EXPECT_LT(maxPoseError2(r.values, gt), 1e-6) << algo;
    EXPECT_GT(r.initial_chi2, r.final_chi2);
  }
}

TEST(Optimizer, ConsistentHelixReachesZeroChi2In3D) {
  std::vector<testing::Pose3> gt;
  const PoseGraph g = testing::helixGraph3(40, 0.05, &gt);
  const OptimizeResult r = optimize(g, OptimizerParams{});
  EXPECT_TRUE(converged(r.termination));
  EXPECT_LT(r.final_chi2, 1e-10);
  for (std::size_t i = 0; i < gt.size(); ++i) {
    EXPECT_LT((r.values[i].t - gt[i].t).norm(), 1e-6);
    EXPECT_LT(r.values[i].q.angularDistance(gt[i].q), 1e-6);
  }
}

TEST(Optimizer, EigenAndCholmodAgree) {
  const PoseGraph g = testing::helixGraph3(30, 0.05);
  OptimizerParams a, b;
  a.linear_solver = "eigen_ldlt";
  b.linear_solver = haveCholmod() ? "cholmod" : "eigen_ldlt";
  EXPECT_NEAR(optimize(g, a).final_chi2, optimize(g, b).final_chi2, 1e-9);
}

TEST(Optimizer, RobustKernelRejectsFalseLoopClosure) {
  const auto gt = testing::circle2(40, 5.0);
  PoseGraph g = testing::loopGraph2(gt, 0.0);
  // A wrong loop closure claiming pose 10 sits on top of pose 30.
  g.addFactor(std::make_shared<RelativePoseFactor2>(Key(10), Key(30), Eigen::Vector3d(0, 0, 0),
                                                    Eigen::Vector3d(100, 100, 400).asDiagonal(), FactorRole::LoopClosure));
  const OptimizeResult plain = optimize(g, OptimizerParams{});
  EXPECT_GT(maxPoseError2(plain.values, gt), 1.0);  // least squares is dragged away
  for (const char* kernel : {"dcs", "cauchy"}) {
    PoseGraph robust = g;
    for (std::size_t f = 0; f < robust.factors().size(); ++f)
      if (robust.factors()[f].factor->role() == FactorRole::LoopClosure)
        robust.setKernel(f, makeRobustKernel(kernel, 1.0));
    const OptimizeResult r = optimize(robust, OptimizerParams{});
    EXPECT_LT(maxPoseError2(r.values, gt), 0.05) << kernel;
  }
}

/// A lawn-mower path over a rows×cols grid, odometry along it and loop
/// closures to the pose in the previous row; the guess has uniformly random
/// headings and positions (a "missing" initial guess).
PoseGraph gridGraph(int rows, int cols, std::vector<Eigen::Vector3d>& gt, unsigned seed) {
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      const bool fwd = r % 2 == 0;
      gt.push_back({fwd ? c : cols - 1 - c, static_cast<double>(r), fwd ? 0.0 : M_PI});
    }
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-M_PI, M_PI);
  PoseGraph g;
  for (std::size_t i = 0; i < gt.size(); ++i)
    g.addVariable(i == 0 ? Variable::makeSe2(Key(i), 0, 0, 0, true) : Variable::makeSe2(Key(i), u(rng), u(rng), u(rng)));
  const Eigen::Matrix3d info = Eigen::Vector3d(10, 10, 100).asDiagonal();
  auto edge = [&](std::size_t a, std::size_t b) {
    g.addFactor(std::make_shared<RelativePoseFactor2>(Key(a), Key(b), testing::between2(gt[a], gt[b]), info,
                                                      b == a + 1 ? FactorRole::Odometry : FactorRole::LoopClosure));
  };
  for (std::size_t i = 0; i + 1 < gt.size(); ++i) edge(i, i + 1);
  for (int r = 1; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      const int prev_c = cols - 1 - c;  // the same x in the previous row
      edge(static_cast<std::size_t>((r - 1) * cols + prev_c), static_cast<std::size_t>(r * cols + c));
    }
  return g;
}

TEST(Optimizer, ChordalInitialisationConvergesWherePlainLmFromTheGuessDoesNot) {
  std::vector<Eigen::Vector3d> gt;
  const PoseGraph g = gridGraph(8, 8, gt, 5);
  OptimizerParams p;
  const OptimizeResult from_guess = optimize(g, p);
  EXPECT_GT(from_guess.final_chi2, 1.0);
  InitParams init;
  init.initialization = "chordal";
  const SolveReport r = solvePoseGraph(g, init, p);
  EXPECT_LT(r.result.final_chi2, 1e-8);
  EXPECT_LT(maxPoseError2(r.result.values, gt), 1e-5);
  init.initialization = "auto";
  EXPECT_EQ(solvePoseGraph(g, init, p).initialization, "chordal");
}

TEST(Optimizer, SpanningTreeChainsOdometry) {
  const auto gt = testing::circle2(20, 3.0);
  PoseGraph g = testing::loopGraph2(gt, 2.0);
  const std::vector<Variable> chained = spanningTreeInit(g);
  EXPECT_LT(maxPoseError2(chained, gt), 1e-9);
}

TEST(Optimizer, MarginalCovarianceOfAChainMatchesTheAnalyticValue) {
  // x0 fixed, x1 = x0 ⊕ z with information Ω: cov(x1) in the global tangent = R Ω⁻¹ Rᵀ (translation part).
  PoseGraph g;
  g.addVariable(Variable::makeSe2(Key(0), 0, 0, 0, true));
  g.addVariable(Variable::makeSe2(Key(1), 1, 0, 0));
  const Eigen::Matrix3d info = Eigen::Vector3d(4, 25, 100).asDiagonal();
  g.addFactor(std::make_shared<RelativePoseFactor2>(Key(0), Key(1), Eigen::Vector3d(1, 0, 0), info, FactorRole::Odometry));
  const auto cov = marginalCovariance(g, {Key(0), Key(1)});
  ASSERT_TRUE(cov.has_value());
  EXPECT_LT(cov->block(0).norm(), 1e-15);
  EXPECT_LT((cov->block(1) - Eigen::Matrix3d(info.inverse())).norm(), 1e-12);
}

TEST(Optimizer, DisconnectedGraphWarnsAndAnchorsEachComponent) {
  PoseGraph g = testing::loopGraph2(testing::circle2(5, 1.0), 0.0);
  g.addVariable(Variable::makeSe2(Key(100), 5, 5, 0));
  g.addVariable(Variable::makeSe2(Key(101), 7, 5, 0.2));
  g.addFactor(std::make_shared<RelativePoseFactor2>(Key(100), Key(101), Eigen::Vector3d(1, 0, 0),
                                                    Eigen::Matrix3d::Identity(), FactorRole::Odometry));
  const OptimizeResult r = optimize(g, OptimizerParams{});
  ASSERT_FALSE(r.warnings.empty());
  EXPECT_NE(r.warnings[0].find("disconnected"), std::string::npos);
  EXPECT_NE(r.warnings[0].find("100"), std::string::npos);
  EXPECT_LT(r.final_chi2, 1e-10);
  EXPECT_NEAR(r.values[g.indexOf(Key(100))].se2.x(), 5.0, 1e-12);  // the anchor stays put
}

TEST(Optimizer, BadFactorsAreTypedErrorsNamingTheFactor) {
  PoseGraph g;
  g.addVariable(Variable::makeSe2(Key(0), 0, 0, 0));
  g.addVariable(Variable::makeSe2(Key(1), 1, 0, 0));
  EXPECT_THROW(g.addVariable(Variable::makeSe2(Key(1), 0, 0, 0)), GraphError);
  auto edge = [](Key a, Key b, const Eigen::Matrix3d& info) {
    return std::make_shared<RelativePoseFactor2>(a, b, Eigen::Vector3d(1, 0, 0), info, FactorRole::Odometry);
  };
  try {
    g.addFactor(edge(Key(0), Key(7), Eigen::Matrix3d::Identity()), nullptr, "edge 0-7");
    FAIL();
  } catch (const GraphError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown variable 7"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("edge 0-7"), std::string::npos) << e.what();
  }
  Eigen::Matrix3d nan_info = Eigen::Matrix3d::Identity();
  nan_info(1, 1) = std::nan("");
  EXPECT_THROW(g.addFactor(edge(Key(0), Key(1), nan_info)), GraphError);
  EXPECT_THROW(g.addFactor(edge(Key(0), Key(1), -Eigen::Matrix3d::Identity())), GraphError);
  EXPECT_THROW(g.addFactor(edge(Key(0), Key(1), Eigen::Matrix3d::Zero())), GraphError);
  const PoseGraph g3 = testing::helixGraph3(4, 0.0);
  PoseGraph mixed = g3;
  EXPECT_THROW(mixed.addFactor(edge(Key(0), Key(1), Eigen::Matrix3d::Identity())), GraphError);  // SE2 on SE3
  EXPECT_TRUE(g.factors().empty());
}

}  // namespace
}  // namespace slamnav::backend
