// Incremental mode: leaves placed without solves, moved sets, agreement with
// batch on a real graph replayed edge by edge, marginals.
#include <gtest/gtest.h>

#include <algorithm>

#include "TestGraphs.h"
#include "slamnav/backend/GraphFileIo.h"
#include "slamnav/backend/IncrementalOptimizer.h"
#include "slamnav/backend/PoseGraphSolver.h"

namespace slamnav::backend {
namespace {

TEST(Incremental, OdometryLeavesArePlacedWithoutASolveAndOnlyTheyMove) {
  IncrementalOptimizer opt;
  opt.addVariable(Variable::makeSe2(Key(0), 0, 0, 0, true));
  opt.update();
  opt.addVariable(Variable::makeSe2(Key(1), 5, 5, 0));  // a poor guess
  opt.addFactor(std::make_shared<RelativePoseFactor2>(Key(0), Key(1), Eigen::Vector3d(1, 0, M_PI / 2),
                                                      Eigen::Matrix3d::Identity(), FactorRole::Odometry));
  const UpdateResult r = opt.update();
  EXPECT_FALSE(r.solved);
  ASSERT_EQ(r.moved.size(), 1u);
  EXPECT_EQ(r.moved[0], Key(1));
  EXPECT_NEAR(opt.variable(Key(1)).se2.x(), 1.0, 1e-12);
  EXPECT_NEAR(opt.variable(Key(1)).se2.z(), M_PI / 2, 1e-12);
}

TEST(Incremental, LoopClosureMovesThePosesOfTheLoop) {
  const auto gt = testing::circle2(20, 4.0);
  const PoseGraph full = testing::loopGraph2(gt, 0.0);
  IncrementalOptimizer opt;
  // Odometry slightly biased so that the loop closure has something to correct.
  for (std::size_t i = 0; i < gt.size(); ++i) {
    opt.addVariable(full.variables()[i]);
    if (i > 0) {
      const auto* f = static_cast<const RelativePoseFactor2*>(full.factors()[i - 1].factor.get());
      opt.addFactor(std::make_shared<RelativePoseFactor2>(Key(i - 1), Key(i), f->measurement() + Eigen::Vector3d(0.02, 0, 0.01),
                                                          f->information(), FactorRole::Odometry));
    }
    opt.update();
  }
  opt.addFactor(full.factors().back().factor);
  const UpdateResult r = opt.update();
  EXPECT_TRUE(r.solved);
  EXPECT_GE(r.moved.size(), 15u);
  EXPECT_EQ(std::count(r.moved.begin(), r.moved.end(), Key(0)), 0);  // the anchor never moves
  const auto cov = opt.marginalCovariance({Key(10)});
  ASSERT_TRUE(cov.has_value());
  EXPECT_GT(cov->block(0).trace(), 0.0);
}

TEST(Incremental, ReplayOfIntelPrefixMatchesBatchChi2) {
  // The first 600 poses of the Intel graph with every edge among them (its loop
  // closures included), added in pose order as a SLAM front end would.
  constexpr int kPoses = 600;
  const GraphFile file = loadGraphFile(std::string(SLAMNAV_SHARED_DATASETS) + "/posegraph/intel.g2o.gz");
  const PoseGraph& all = file.graph;
  std::vector<std::pair<int, std::size_t>> order;  // (newest pose, factor)
  for (std::size_t f = 0; f < all.factors().size(); ++f) {
    const auto& vars = all.factorVariables(f);
    const int top = *std::max_element(vars.begin(), vars.end());
    if (top < kPoses) order.push_back({top, f});
  }
  std::stable_sort(order.begin(), order.end());
  IncrementalOptimizer opt;
  PoseGraph batch_graph;
  int next = 0;
  std::size_t solves = 0;
  for (const auto& [top, f] : order) {
    for (; next <= top; ++next) {
      Variable v = all.variables()[next];
      v.fixed = next == 0;
      opt.addVariable(v);
      batch_graph.addVariable(v);
    }
    opt.addFactor(all.factors()[f].factor);
    batch_graph.addFactor(all.factors()[f].factor);
    const UpdateResult r = opt.update();
    ASSERT_FALSE(r.failed);
    solves += r.solved ? 1 : 0;
  }
  EXPECT_GT(solves, 50u);  // loop closures triggered solves
  const double batch = solvePoseGraph(batch_graph, InitParams{}, OptimizerParams{}).result.final_chi2;
  EXPECT_GT(batch, 1.0);
  EXPECT_NEAR(opt.chi2(), batch, 1e-3 * batch) << "incremental " << opt.chi2() << " batch " << batch;
}

TEST(Incremental, BadFactorIsRejectedAndTheOptimiserStaysUsable) {
  IncrementalOptimizer opt;
  opt.addVariable(Variable::makeSe2(Key(0), 0, 0, 0, true));
  EXPECT_THROW(opt.addFactor(std::make_shared<RelativePoseFactor2>(Key(0), Key(9), Eigen::Vector3d(1, 0, 0),
                                                                   Eigen::Matrix3d::Identity(), FactorRole::Odometry)),
               GraphError);
  EXPECT_THROW(opt.addVariable(Variable::makeSe2(Key(0), 0, 0, 0)), GraphError);
  opt.addVariable(Variable::makeSe2(Key(1), 0, 0, 0));
  opt.addFactor(std::make_shared<RelativePoseFactor2>(Key(0), Key(1), Eigen::Vector3d(1, 0, 0),
                                                      Eigen::Matrix3d::Identity(), FactorRole::Odometry));
  EXPECT_FALSE(opt.update().failed);
  EXPECT_NEAR(opt.variable(Key(1)).se2.x(), 1.0, 1e-12);
}

}  // namespace
}  // namespace slamnav::backend
