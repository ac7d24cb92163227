// Incremental mode: leaves placed without solves, moved sets, agreement with
// batch (SE2 and SE3) and with full re-factorisation, marginals, bad input.
#include <gtest/gtest.h>

#include <algorithm>

#include "TestGraphs.h"
#include "slamnav/backend/GraphFileIo.h"
#include "slamnav/backend/IncrementalOptimizer.h"
#include "slamnav/backend/Marginals.h"
#include "slamnav/backend/PoseGraphSolver.h"
#include "slamnav/config/Loader.h"

namespace slamnav::backend {
namespace {

/// Edges in the order a front end produces them (by their newest variable), one update each.
std::vector<std::size_t> onlineOrder(const PoseGraph& g) {
  std::vector<std::pair<int, std::size_t>> order;
  for (std::size_t f = 0; f < g.factors().size(); ++f) {
    const auto& vars = g.factorVariables(f);
    order.push_back({*std::max_element(vars.begin(), vars.end()), f});
  }
  std::stable_sort(order.begin(), order.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<std::size_t> out;
  for (const auto& o : order) out.push_back(o.second);
  return out;
}

/// Replays `g` into `opt`; `check` is called after every update.
template <class Check>
void replay(const PoseGraph& g, IncrementalOptimizer& opt, Check check) {
  int next = 0;
  for (std::size_t f : onlineOrder(g)) {
    const auto& vars = g.factorVariables(f);
    for (; next <= *std::max_element(vars.begin(), vars.end()); ++next) opt.addVariable(g.variables()[next]);
    opt.addFactor(g.factors()[f].factor, g.factors()[f].kernel);
    check(opt.update());
  }
}

/// A planar loop with noisy measurements and chords (a non-zero optimum).
PoseGraph noisyLoops2(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n01;
  const auto gt = testing::circle2(n, 6.0);
  PoseGraph g;
  for (int i = 0; i < n; ++i) g.addVariable(Variable::makeSe2(Key(i), gt[i].x(), gt[i].y(), gt[i].z(), i == 0));
  const Eigen::Matrix3d info = Eigen::Vector3d(100, 100, 400).asDiagonal();
  auto edge = [&](int i, int j, FactorRole role) {
    const Eigen::Vector3d noise(0.05 * n01(rng), 0.05 * n01(rng), 0.02 * n01(rng));
    g.addFactor(std::make_shared<RelativePoseFactor2>(Key(i), Key(j), testing::between2(gt[i], gt[j]) + noise, info, role));
  };
  for (int i = 1; i < n; ++i) {
    edge(i - 1, i, FactorRole::Odometry);
    if (i % 5 == 0) edge(i - 4, i, FactorRole::LoopClosure);
    if (i % 11 == 0) edge(std::uniform_int_distribution<int>(0, i - 6)(rng), i, FactorRole::LoopClosure);
  }
  edge(n - 1, 0, FactorRole::LoopClosure);
  return g;
}

/// Converges at every update: the incremental estimate is then the batch optimum of the graph so far.
IncrementalParams exactParams() {
  IncrementalParams p;
  p.relinearize_threshold = 1e-9;
  p.max_iterations_per_update = 30;
  p.wildfire_threshold = 0;
  p.full_relinearize_every = 0;
  return p;
}

double maxDistance(const PoseGraph& a, const std::vector<Variable>& b) {
  double d = 0;
  for (std::size_t v = 0; v < b.size(); ++v) d = std::max(d, a.variables()[v].distance(b[v]));
  return d;
}

TEST(Incremental, EqualsBatchOnRandomPlanarGraphsWithLoops) {
  for (unsigned seed : {1u, 2u, 3u}) {
    const PoseGraph g = noisyLoops2(60, seed);
    IncrementalOptimizer opt(exactParams());
    replay(g, opt, [](const UpdateResult& r) { ASSERT_FALSE(r.failed); });
    const OptimizeResult batch = optimize(g, OptimizerParams{});
    EXPECT_GT(batch.final_chi2, 1.0);
    EXPECT_NEAR(opt.chi2(), batch.final_chi2, 1e-7 * batch.final_chi2) << "seed " << seed;
    EXPECT_LT(maxDistance(opt.graph(), batch.values), 1e-5) << "seed " << seed;  // batch LM's own tolerance
  }
}

TEST(Incremental, EqualsBatchOnA3dGraphWithLoops) {
  std::vector<testing::Pose3> truth;
  const PoseGraph g = testing::helixGraph3(40, 0.05, &truth);
  IncrementalOptimizer opt(exactParams());
  replay(g, opt, [](const UpdateResult& r) { ASSERT_FALSE(r.failed); });
  const OptimizeResult batch = optimize(g, OptimizerParams{});
  EXPECT_LT(opt.chi2(), 1e-10);  // exact measurements: the optimum is the truth
  EXPECT_LT(maxDistance(opt.graph(), batch.values), 1e-6);
  for (std::size_t i = 0; i < truth.size(); ++i)
    EXPECT_LT((opt.graph().variables()[i].t - truth[i].t).norm(), 1e-6) << i;
}

TEST(Incremental, PartialFactorisationStaysEqualToFullRefactorisationAcrossLoopClosures) {
  // The first 400 poses of Intel with their loop closures: after every update the kept-and-updated
  // factor gives the same estimate as re-factorising everything (same linearisation decisions).
  const GraphFile file = loadGraphFile(std::string(SLAMNAV_SHARED_DATASETS) + "/posegraph/intel.g2o.gz");
  PoseGraph prefix;
  for (int v = 0; v < 400; ++v) {
    Variable x = file.graph.variables()[v];
    x.fixed = v == 0;
    prefix.addVariable(x);
  }
  for (std::size_t f = 0; f < file.graph.factors().size(); ++f) {
    const auto& vars = file.graph.factorVariables(f);
    if (*std::max_element(vars.begin(), vars.end()) < 400) prefix.addFactor(file.graph.factors()[f].factor);
  }
  IncrementalParams partial;
  partial.wildfire_threshold = 0;
  IncrementalParams full = partial;
  full.factorization = "full";
  IncrementalOptimizer a(partial), b(full);
  std::vector<UpdateResult> rb;
  replay(prefix, b, [&](const UpdateResult& r) { rb.push_back(r); });
  std::size_t k = 0, solves = 0;
  double worst = 0;
  replay(prefix, a, [&](const UpdateResult& r) {
    ASSERT_EQ(r.solved, rb[k].solved) << "update " << k;
    solves += r.solved ? 1 : 0;
    ++k;
  });
  worst = maxDistance(a.graph(), b.graph().variables());
  EXPECT_GT(solves, 30u);
  EXPECT_LT(worst, 1e-7);
  EXPECT_NEAR(a.chi2(), b.chi2(), 1e-8 * b.chi2());
}

TEST(Incremental, CliqueAndColumnFactorisationsGiveTheSameEstimatesAndMovedSets) {
  // The clique (multifrontal, cached subtree updates) and the column (left-looking) re-elimination are
  // the same algebra: with an exact back-substitution every update gives the same estimates, χ² and moved set.
  for (unsigned seed : {4u, 5u}) {
    const PoseGraph g = noisyLoops2(80, seed);
    IncrementalParams cliques;
    cliques.wildfire_threshold = 0;
    cliques.full_relinearize_every = 0;  // the two modes gate the periodic slice differently
    IncrementalParams columns = cliques;
    columns.factorization = "column";
    IncrementalOptimizer a(cliques), b(columns);
    std::vector<UpdateResult> rb;
    replay(g, b, [&](const UpdateResult& r) { rb.push_back(r); });
    std::size_t k = 0, orphaned = 0;
    replay(g, a, [&](const UpdateResult& r) {
      ASSERT_FALSE(r.failed);
      ASSERT_EQ(r.solved, rb[k].solved) << "update " << k;
      auto ka = r.moved, kb = rb[k].moved;
      std::sort(ka.begin(), ka.end());
      std::sort(kb.begin(), kb.end());
      EXPECT_EQ(ka, kb) << "update " << k;
      EXPECT_NEAR(r.chi2, rb[k].chi2, 1e-9 * (1 + rb[k].chi2)) << "update " << k;
      orphaned += r.cliques > 0 && r.eliminated < a.graph().variables().size() ? 1 : 0;
      ++k;
    });
    EXPECT_LT(maxDistance(a.graph(), b.graph().variables()), 1e-9);
    EXPECT_GT(orphaned, 20u);  // most solves re-eliminate only part of the factor
  }
}

TEST(Incremental, CliqueFactorisationReachesTheBatchOptimumOnSe3WithLoops) {
  std::vector<testing::Pose3> truth;
  const PoseGraph g = testing::helixGraph3(60, 0.05, &truth);
  IncrementalParams p;  // defaults: cliques, wildfire, fluid + sliced re-linearisation
  IncrementalOptimizer opt(p);
  std::size_t partial = 0;
  replay(g, opt, [&](const UpdateResult& r) {
    ASSERT_FALSE(r.failed);
    if (r.solved && r.eliminated < opt.graph().variables().size() - 1) ++partial;
  });
  for (int i = 0; i < 3; ++i) opt.update();  // work off pending re-linearisations
  const OptimizeResult batch = optimize(g, OptimizerParams{});
  EXPECT_LT(opt.chi2(), 1e-6);
  EXPECT_LT(maxDistance(opt.graph(), batch.values), 1e-3);
  EXPECT_GT(partial, 5u);
}

TEST(Incremental, LocalLoopMovesOnlyItsNeighbourhoodAndABigLoopMovesTheLoop) {
  IncrementalOptimizer opt;
  const Eigen::Matrix3d info = Eigen::Vector3d(100, 100, 400).asDiagonal();
  opt.addVariable(Variable::makeSe2(Key(0), 0, 0, 0, true));
  opt.update();
  auto corridor = [&](int from, int to) {  // a straight corridor with a small yaw drift in the odometry
    for (int i = from; i < to; ++i) {
      opt.addVariable(Variable::makeSe2(Key(i), 0, 0, 0));
      opt.addFactor(std::make_shared<RelativePoseFactor2>(Key(i - 1), Key(i), Eigen::Vector3d(1, 0, 0.002), info,
                                                          FactorRole::Odometry));
      ASSERT_FALSE(opt.update().solved);
    }
  };
  auto localLoop = [&](int i, int j) {  // pose j seen again from pose i slightly off the odometry chain
    opt.addFactor(std::make_shared<RelativePoseFactor2>(Key(i), Key(j), Eigen::Vector3d(j - i, 0.05, 0.0), info,
                                                        FactorRole::LoopClosure));
    return opt.update();
  };
  corridor(1, 90);
  ASSERT_TRUE(localLoop(84, 89).solved);  // the first solve builds the factor
  corridor(90, 100);
  const UpdateResult local = localLoop(94, 99);
  ASSERT_TRUE(local.solved);
  auto moved = [](const UpdateResult& r, int k) { return std::count(r.moved.begin(), r.moved.end(), Key(k)) > 0; };
  EXPECT_TRUE(moved(local, 97));
  EXPECT_FALSE(moved(local, 10));
  EXPECT_FALSE(moved(local, 50));
  EXPECT_LT(local.eliminated, 30u);  // only the top of the elimination tree was re-eliminated
  EXPECT_LT(local.back_substituted, 50u);
  // Big loop: the end of the corridor is the start (a ring), every pose moves.
  opt.addFactor(std::make_shared<RelativePoseFactor2>(Key(99), Key(0), Eigen::Vector3d(1, 0, 0), info,
                                                      FactorRole::LoopClosure));
  const UpdateResult big = opt.update();
  EXPECT_GE(big.back_substituted, 90u);  // few columns change (the anchor is held) but Δ changes everywhere
  ASSERT_TRUE(big.solved);
  EXPECT_GE(big.moved.size(), 90u);
  EXPECT_FALSE(moved(big, 0));  // the anchor never moves
}

TEST(Incremental, MarginalCovarianceEqualsBatchAtTheOptimum) {
  const PoseGraph g = noisyLoops2(40, 5);
  IncrementalOptimizer opt(exactParams());
  replay(g, opt, [](const UpdateResult&) {});
  const auto inc = opt.marginalCovariance({Key(7), Key(33)});
  const auto batch = marginalCovariance(opt.graph(), {Key(7), Key(33)});
  ASSERT_TRUE(inc && batch);
  EXPECT_LT((inc->joint - batch->joint).norm(), 1e-6 * batch->joint.norm());
  EXPECT_GT(inc->block(1).trace(), inc->block(0).trace());  // farther round the loop from the anchor
}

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

TEST(Incremental, SlicedFullRelinearisationKeepsTheBatchOptimum) {
  IncrementalParams p = exactParams();
  p.full_relinearize_every = 4;  // a quarter of the variables re-linearised on every solve, on top of the threshold
  for (unsigned seed : {4u, 5u}) {
    const PoseGraph g = noisyLoops2(60, seed);
    IncrementalOptimizer opt(p);
    std::size_t slices = 0;
    replay(g, opt, [&](const UpdateResult& r) {
      ASSERT_FALSE(r.failed);
      slices += r.relinearized_variables.size();
    });
    EXPECT_GT(slices, 200u);
    const OptimizeResult batch = optimize(g, OptimizerParams{});
    EXPECT_NEAR(opt.chi2(), batch.final_chi2, 1e-7 * batch.final_chi2) << "seed " << seed;
    EXPECT_LT(maxDistance(opt.graph(), batch.values), 1e-5) << "seed " << seed;
  }
}

TEST(Incremental, DefaultModeEndsWithinATenthOfAPercentOfBatch) {
  // GTSAM's relinearize_threshold (0.1), one Gauss-Newton step per update, wildfire, sliced full re-linearisation.
  const IncrementalParams defaults;
  EXPECT_DOUBLE_EQ(defaults.relinearize_threshold, 0.1);
  for (unsigned seed : {6u, 7u}) {
    const PoseGraph g = noisyLoops2(300, seed);
    IncrementalOptimizer opt;
    std::size_t solves = 0;
    replay(g, opt, [&](const UpdateResult& r) {
      ASSERT_FALSE(r.failed);
      solves += r.solved ? 1 : 0;
    });
    EXPECT_GT(solves, 50u);
    const OptimizeResult batch = optimize(g, OptimizerParams{});
    EXPECT_NEAR(opt.chi2(), batch.final_chi2, 1e-3 * batch.final_chi2) << "seed " << seed;
    EXPECT_LT(maxDistance(opt.graph(), batch.values), 0.02) << "seed " << seed;
  }
}

TEST(Incremental, PeriodicSliceSkipsVariablesBelowATenthOfTheThreshold) {
  // Default: the slice takes only variables whose |Δ| exceeds relinearize_threshold / 10.
  IncrementalParams p;
  p.relinearize_threshold = 1e9;  // neither the fluid re-linearisation nor the slice can take anything
  p.full_relinearize_every = 5;
  const PoseGraph g = noisyLoops2(60, 8);
  IncrementalOptimizer opt(p);
  std::size_t taken = 0;
  replay(g, opt, [&](const UpdateResult& r) { taken += r.relinearized_variables.size(); });
  EXPECT_EQ(taken, 0u);
  p.relinearize_threshold = 0.1;
  IncrementalOptimizer opt2(p);
  replay(g, opt2, [&](const UpdateResult& r) {
    for (const Key& k : r.relinearized_variables) (void)k;
    taken += r.relinearized_variables.size();
  });
  EXPECT_GT(taken, 0u);
}

TEST(Incremental, RelinearisationSlicesCoverEveryVariable) {
  IncrementalParams p;
  p.factorization = "column";     // session 3's slice: every variable with a Δ above wildfire_threshold
  p.relinearize_threshold = 1e9;  // only the slices re-linearise
  p.full_relinearize_every = 5;
  p.wildfire_threshold = 0;
  const PoseGraph g = noisyLoops2(60, 8);
  IncrementalOptimizer opt(p);
  replay(g, opt, [](const UpdateResult& r) { ASSERT_FALSE(r.failed); });
  // With the graph no longer growing, `every` solves re-linearise every free variable exactly once.
  std::vector<int> count(g.variables().size(), 0);
  for (int s = 0; s < p.full_relinearize_every; ++s) {
    opt.addFactor(g.factors().back().factor);  // a repeated loop closure forces a solve
    const UpdateResult r = opt.update();
    ASSERT_TRUE(r.solved);
    EXPECT_LE(r.relinearized_variables.size(), (g.variables().size() + 4) / 5);
    for (const Key& k : r.relinearized_variables) ++count[opt.graph().indexOf(k)];
  }
  EXPECT_EQ(count[0], 0);  // the fixed anchor has no Δ
  for (std::size_t v = 1; v < count.size(); ++v) EXPECT_EQ(count[v], 1) << "variable " << v;
}

TEST(Incremental, MovedListsExactlyThePosesThatChanged) {
  const PoseGraph g = noisyLoops2(80, 9);
  IncrementalOptimizer opt;
  int next = 0;
  std::size_t solves = 0;
  for (std::size_t f : onlineOrder(g)) {
    const std::vector<Variable> before = opt.graph().variables();
    const auto& vars = g.factorVariables(f);
    for (; next <= *std::max_element(vars.begin(), vars.end()); ++next) opt.addVariable(g.variables()[next]);
    opt.addFactor(g.factors()[f].factor);
    const UpdateResult r = opt.update();
    solves += r.solved ? 1 : 0;
    std::vector<Key> expected;
    for (std::size_t v = 0; v < opt.graph().variables().size(); ++v)
      if (v >= before.size() || opt.graph().variables()[v].distance(before[v]) > IncrementalParams{}.move_threshold)
        expected.push_back(opt.graph().variables()[v].key);
    std::vector<Key> moved = r.moved;
    std::sort(moved.begin(), moved.end());
    std::sort(expected.begin(), expected.end());
    ASSERT_EQ(moved, expected) << "update of factor " << f;
  }
  EXPECT_GT(solves, 10u);
}

TEST(Incremental, ColumnBudgetDefersRelinearisationAndDrainsToTheBatchOptimum) {
  IncrementalParams unlimited_params = exactParams();
  unlimited_params.max_iterations_per_update = 1;
  IncrementalParams p = unlimited_params;
  p.max_update_columns = 8;
  const PoseGraph g = noisyLoops2(60, 10);
  IncrementalOptimizer opt(p), unlimited(unlimited_params);
  std::size_t pending = 0, budgeted_max = 0, unlimited_max = 0;
  replay(g, unlimited, [&](const UpdateResult& r) { unlimited_max = std::max(unlimited_max, r.eliminated); });
  replay(g, opt, [&](const UpdateResult& r) {
    ASSERT_FALSE(r.failed);
    pending += r.pending.size();
    budgeted_max = std::max(budgeted_max, r.eliminated);
    for (const Key& k : r.pending) ASSERT_GE(opt.graph().indexOf(k), 0);
  });
  EXPECT_GT(pending, 0u);
  EXPECT_LT(budgeted_max, unlimited_max);  // the largest update got smaller
  // Updates with nothing new work off what is pending, a budget's worth at a time.
  UpdateResult r;
  int drains = 0;
  do {
    r = opt.update();
    ASSERT_FALSE(r.failed);
    ASSERT_TRUE(r.solved);
  } while (!r.pending.empty() && ++drains < 2000);
  EXPECT_TRUE(r.pending.empty());
  const OptimizeResult batch = optimize(g, OptimizerParams{});
  EXPECT_NEAR(opt.chi2(), batch.final_chi2, 1e-6 * batch.final_chi2);
  EXPECT_LT(maxDistance(opt.graph(), batch.values), 1e-4);
  // With nothing pending and nothing new, update() does nothing.
  EXPECT_FALSE(opt.update().solved);
}

TEST(Incremental, IncrementalKeysAreReadStrictly) {
  auto load = [](const std::string& text) {
    config::Loader l(config::IniFile::fromString(text, "t.ini"));
    return l.load<IncrementalParams>("incremental");
  };
  const IncrementalParams p = load("[incremental]\nfactorization = full\nwildfire_threshold = 0.001\n");
  EXPECT_EQ(p.factorization, "full");
  EXPECT_DOUBLE_EQ(p.wildfire_threshold, 0.001);
  EXPECT_THROW(load("[incremental]\nfactorization = bayes_tree\n"), common::ConfigError);
  EXPECT_THROW(load("[incremental]\nwildfire_threshold = -1\n"), common::ConfigError);
  EXPECT_EQ(load("[incremental]\nmax_update_columns = 200\n").max_update_columns, 200);
  EXPECT_THROW(load("[incremental]\nmax_update_columns = -5\n"), common::ConfigError);
}

}  // namespace
}  // namespace slamnav::backend
