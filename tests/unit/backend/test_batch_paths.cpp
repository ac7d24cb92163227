// The batch solver's fast paths: the block-level fill-reducing order (H laid out
// in it, factorised as given), the chord step that ends a run without a last
// factorisation, the complex-form SE(2) chordal initialisation, and optimize()
// from explicit initial values.
#include <gtest/gtest.h>

#include <Eigen/SparseCholesky>
#include <numeric>

#include "TestGraphs.h"
#include "slamnav/backend/BlockOrdering.h"
#include "slamnav/backend/Gauge.h"
#include "slamnav/backend/GraphFileIo.h"
#include "slamnav/backend/Initialization.h"
#include "slamnav/backend/NormalEquations.h"
#include "slamnav/backend/Optimizer.h"

namespace slamnav::backend {
namespace {

/// A planar rows × cols grid of poses (right and down neighbours), noisy measurements, pose 0 fixed.
PoseGraph grid(int rows, int cols, double meas_noise, unsigned seed = 3) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n01(0.0, 1.0);
  PoseGraph g;
  auto id = [&](int r, int c) { return r * cols + c; };
  std::vector<Eigen::Vector3d> gt;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      gt.push_back({2.0 * c, 2.0 * r, 0.1 * (r + c)});
      g.addVariable(Variable::makeSe2(Key(id(r, c)), gt.back().x() + 0.05 * n01(rng), gt.back().y() + 0.05 * n01(rng),
                                      gt.back().z() + 0.01 * n01(rng), id(r, c) == 0));
    }
  const Eigen::Matrix3d info = Eigen::Vector3d(100, 100, 400).asDiagonal();
  auto edge = [&](int a, int b) {
    Eigen::Vector3d z = testing::between2(gt[a], gt[b]);
    z += meas_noise * Eigen::Vector3d(n01(rng), n01(rng), 0.3 * n01(rng));
    g.addFactor(std::make_shared<RelativePoseFactor2>(Key(a), Key(b), z, info, FactorRole::Odometry));
  };
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      if (c + 1 < cols) edge(id(r, c), id(r, c + 1));
      if (r + 1 < rows) edge(id(r, c), id(r + 1, c));
    }
  return g;
}

long factorNonZeros(const Eigen::SparseMatrix<double>& H) {
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Upper, Eigen::NaturalOrdering<int>> ldlt(H);
  EXPECT_EQ(ldlt.info(), Eigen::Success);
  return ldlt.matrixL().nestedExpression().nonZeros();
}

TEST(BlockOrder, IsAPermutationOfTheFreeVariablesAndCutsFillOnAGrid) {
  const PoseGraph g = grid(15, 15, 0.01);
  const Gauge gauge = chooseGauge(g);
  std::vector<int> order = fillReducingOrder(g, gauge.held);
  ASSERT_EQ(order.size(), g.variables().size() - 1);  // pose 0 is held
  std::vector<int> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  std::vector<int> expected(g.variables().size() - 1);
  std::iota(expected.begin(), expected.end(), 1);
  EXPECT_EQ(sorted, expected);
  BlockHessian by_index(g, gauge.held), by_order(g, gauge.held, order);
  linearizeInto(g, g.variables(), by_index);
  linearizeInto(g, g.variables(), by_order);
  // Row-major numbering of a grid fills a band of width `cols`; minimum degree does much better.
  const long natural = factorNonZeros(by_index.matrix()), ordered = factorNonZeros(by_order.matrix());
  EXPECT_LT(ordered, 0.75 * natural) << ordered << " vs " << natural;
}

TEST(BlockOrder, PreorderedSolveEqualsTheSolverWithItsOwnOrdering) {
  const PoseGraph g = grid(10, 12, 0.02);
  const Gauge gauge = chooseGauge(g);
  const std::vector<int> order = fillReducingOrder(g, gauge.held);
  BlockHessian plain(g, gauge.held), ordered(g, gauge.held, order);
  linearizeInto(g, g.variables(), plain);
  linearizeInto(g, g.variables(), ordered);
  auto a = makeLinearSolver("eigen_ldlt", 3), b = makePreorderedLinearSolver("eigen_ldlt", 3);
  a->analyze(plain.matrix());
  b->analyze(ordered.matrix());
  ASSERT_TRUE(a->factorize(plain.matrix()));
  ASSERT_TRUE(b->factorize(ordered.matrix()));
  const Eigen::VectorXd da = a->solve(Eigen::VectorXd(-plain.gradient()));
  const Eigen::VectorXd db = b->solve(Eigen::VectorXd(-ordered.gradient()));
  double worst = 0;
  for (int v = 1; v < static_cast<int>(g.variables().size()); ++v)
    worst = std::max(worst, (da.segment<3>(plain.offset(v)) - db.segment<3>(ordered.offset(v))).cwiseAbs().maxCoeff());
  EXPECT_LT(worst, 1e-10);
  EXPECT_GT(da.norm(), 1e-3);  // a real step, not a trivial one
}

TEST(Optimizer, StructureChangeBetweenRunsIsAnalysedAgain) {
  // A loop closure added after a first solve: the second run analyses the new pattern and
  // reaches the optimum of the new graph (= GN from scratch with the index-ordered solver).
  PoseGraph g = grid(6, 6, 0.02);
  const OptimizeResult first = optimize(g, OptimizerParams{});
  ASSERT_TRUE(converged(first.termination));
  g.setValues(first.values);
  g.addFactor(std::make_shared<RelativePoseFactor2>(Key(0), Key(35), Eigen::Vector3d(10.0, 10.0, 0.95),
                                                    Eigen::Matrix3d::Identity() * 50, FactorRole::LoopClosure));
  const OptimizeResult second = optimize(g, OptimizerParams{});
  ASSERT_TRUE(converged(second.termination));
  EXPECT_LT(second.final_chi2, g.chi2() - 0.1);  // the new factor pulled the graph
  // Reference: plain Gauss–Newton steps with Eigen's own AMD on the index-ordered H.
  std::vector<Variable> x = first.values;
  const Gauge gauge = chooseGauge(g);
  for (int it = 0; it < 20; ++it) {
    BlockHessian H(g, gauge.held);
    linearizeInto(g, x, H);
    auto s = makeLinearSolver("eigen_ldlt", 3);
    s->analyze(H.matrix());
    ASSERT_TRUE(s->factorize(H.matrix()));
    x = applyStep(x, H, s->solve(Eigen::VectorXd(-H.gradient())));
  }
  EXPECT_NEAR(second.final_chi2, g.chi2(x), 1e-6 * g.chi2(x));
  for (std::size_t v = 0; v < x.size(); ++v) EXPECT_LT(second.values[v].distance(x[v]), 1e-5) << v;
}

TEST(Optimizer, ChordStepEndsTheRunWithoutALastFactorisation) {
  const GraphFile intel = loadGraphFile(std::string(SLAMNAV_SHARED_DATASETS) + "/posegraph/intel.g2o.gz");
  const OptimizeResult r = optimize(intel.graph, OptimizerParams{});
  EXPECT_EQ(r.termination, Termination::RelativeDecrease);
  EXPECT_EQ(r.factorizations, r.iterations - 1);  // the last step reused the previous factorisation
  EXPECT_LT(r.final_chi2, 44.4179);               // Ceres 2.1 from the same guess: 44.4178
  // Nothing left to gain: restarting from the result moves χ² by less than the tolerance.
  const OptimizeResult again = optimize(intel.graph, r.values, OptimizerParams{});
  EXPECT_LT(r.final_chi2 - again.final_chi2, 1e-6 * r.final_chi2);
}

TEST(Initialization, PlanarChordalEqualsTheSe3ChordalOfTheEmbeddedGraph) {
  // Noisy measurements, so the relaxation is not exact: the complex-form SE(2) solve must give
  // the same rotations and translations as the 3×3 rotation-matrix relaxation of the same graph in SE(3).
  const PoseGraph g2 = grid(5, 7, 0.05, 11);
  PoseGraph g3;
  for (const auto& v : g2.variables())
    g3.addVariable(Variable::makeSe3(v.key, Eigen::Vector3d(v.se2.x(), v.se2.y(), 0),
                                     Eigen::Quaterniond(Eigen::AngleAxisd(v.se2.z(), Eigen::Vector3d::UnitZ())), v.fixed));
  for (const auto& e : g2.factors()) {
    const auto& f = dynamic_cast<const RelativePoseFactor2&>(*e.factor);
    Eigen::Matrix<double, 6, 6> info = Eigen::Matrix<double, 6, 6>::Zero();
    info.diagonal() << 100, 100, 100, 400, 400, 400;
    g3.addFactor(std::make_shared<RelativePoseFactor3>(
        f.keys()[0], f.keys()[1], Eigen::Vector3d(f.measurement().x(), f.measurement().y(), 0),
        Eigen::Quaterniond(Eigen::AngleAxisd(f.measurement().z(), Eigen::Vector3d::UnitZ())), info,
        FactorRole::Odometry));
  }
  const std::vector<Variable> c2 = chordalInit(g2), c3 = chordalInit(g3);
  double worst_t = 0, worst_r = 0, moved = 0;
  for (std::size_t v = 0; v < c2.size(); ++v) {
    worst_t = std::max(worst_t, (c2[v].se2.head<2>() - c3[v].t.head<2>()).norm());
    const double yaw3 = std::atan2(c3[v].rotation3()(1, 0), c3[v].rotation3()(0, 0));
    worst_r = std::max(worst_r, std::abs(std::remainder(c2[v].se2.z() - yaw3, 2 * M_PI)));
    moved = std::max(moved, c2[v].distance(g2.variables()[v]));
  }
  EXPECT_LT(worst_t, 1e-8);
  EXPECT_LT(worst_r, 1e-8);
  EXPECT_GT(moved, 1e-3);  // the initialisation did change the guess
}

TEST(Optimizer, ExplicitInitialValuesEqualSettingThemOnTheGraph) {
  const PoseGraph g = grid(5, 5, 0.02);
  const std::vector<Variable> start = chordalInit(g);
  PoseGraph copy = g;
  copy.setValues(start);
  const OptimizeResult a = optimize(g, start, OptimizerParams{}), b = optimize(copy, OptimizerParams{});
  EXPECT_EQ(a.final_chi2, b.final_chi2);
  EXPECT_EQ(a.iterations, b.iterations);
  EXPECT_THROW(optimize(g, std::vector<Variable>(3), OptimizerParams{}), GraphError);
}

}  // namespace
}  // namespace slamnav::backend

namespace slamnav::backend {
namespace {

TEST(Factors, FixedSizeChi2OfARelativePoseEqualsTheResidualForm) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-4.0, 4.0);
  Eigen::Matrix3d info;
  info << 50, 3, -2, 3, 40, 1, -2, 1, 300;
  for (int i = 0; i < 50; ++i) {
    const RelativePoseFactor2 f(Key(0), Key(1), Eigen::Vector3d(u(rng), u(rng), u(rng)), info, FactorRole::Odometry);
    const Variable a = Variable::makeSe2(Key(0), u(rng), u(rng), u(rng)), b = Variable::makeSe2(Key(1), u(rng), u(rng), u(rng));
    const VariableRefs refs{&a, &b};
    const Residual r = f.residual(refs);
    EXPECT_NEAR(f.chi2(refs), r.dot(info * r), 1e-9 * (1 + r.dot(info * r)));
  }
}

}  // namespace
}  // namespace slamnav::backend
