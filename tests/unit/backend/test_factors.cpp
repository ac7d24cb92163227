// Analytic Jacobians of every factor against central numeric differences on
// the same manifold retraction the optimiser uses.
#include <gtest/gtest.h>

#include <random>

#include "TestGraphs.h"
#include "slamnav/backend/GnssFactor.h"
#include "slamnav/backend/Optimizer.h"

namespace slamnav::backend {
namespace {

Variable randomVariable(VariableKind kind, std::mt19937& rng, Key k) {
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  if (kind == VariableKind::Se2) return Variable::makeSe2(k, u(rng), u(rng), u(rng));
  const auto p = testing::randomPose3(rng);
  return Variable::makeSe3(k, p.t, p.q);
}

/// max |J_analytic − J_numeric| over all variables of the factor.
double jacobianError(const Factor& f, std::vector<Variable> vars) {
  VariableRefs refs{};
  for (std::size_t i = 0; i < vars.size(); ++i) refs[i] = &vars[i];
  Linearization lin;
  f.linearize(refs, lin);
  EXPECT_LT((lin.r - f.residual(refs)).norm(), 1e-12);
  double worst = 0;
  const double h = 1e-6;
  for (std::size_t i = 0; i < vars.size(); ++i) {
    const Variable base = vars[i];
    for (int c = 0; c < base.dim(); ++c) {
      Eigen::VectorXd d = Eigen::VectorXd::Zero(base.dim());
      d[c] = h;
      vars[i] = base;
      vars[i].retract(d.data());
      const Residual rp = f.residual(refs);
      d[c] = -h;
      vars[i] = base;
      vars[i].retract(d.data());
      const Residual rm = f.residual(refs);
      vars[i] = base;
      const Eigen::VectorXd numeric = (rp - rm) / (2 * h);
      worst = std::max(worst, (numeric - lin.J[i].col(c)).cwiseAbs().maxCoeff());
    }
  }
  return worst;
}

TEST(Factors, RelativePose2JacobianMatchesNumeric) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    auto a = randomVariable(VariableKind::Se2, rng, Key(0)), b = randomVariable(VariableKind::Se2, rng, Key(1));
    const RelativePoseFactor2 f(Key(0), Key(1), {0.3, -0.2, 0.4}, Eigen::Matrix3d::Identity(), FactorRole::Odometry);
    EXPECT_LT(jacobianError(f, {a, b}), 1e-6);
  }
}

TEST(Factors, RelativePose3JacobianMatchesNumeric) {
  std::mt19937 rng(8);
  for (int trial = 0; trial < 20; ++trial) {
    auto a = randomVariable(VariableKind::Se3, rng, Key(0)), b = randomVariable(VariableKind::Se3, rng, Key(1));
    const auto m = testing::randomPose3(rng);
    const RelativePoseFactor3 f(Key(0), Key(1), m.t, m.q, Eigen::Matrix<double, 6, 6>::Identity(), FactorRole::LoopClosure);
    EXPECT_LT(jacobianError(f, {a, b}), 1e-6);
  }
}

TEST(Factors, PriorJacobiansMatchNumeric) {
  std::mt19937 rng(9);
  const PriorFactor2 p2(Key(0), {1, 2, 0.5}, Eigen::Matrix3d::Identity());
  EXPECT_LT(jacobianError(p2, {randomVariable(VariableKind::Se2, rng, Key(0))}), 1e-6);
  const auto m = testing::randomPose3(rng);
  const PriorFactor3 p3(Key(0), m.t, m.q, Eigen::Matrix<double, 6, 6>::Identity());
  EXPECT_LT(jacobianError(p3, {randomVariable(VariableKind::Se3, rng, Key(0))}), 1e-6);
}

TEST(Factors, GnssWithLeverArmJacobiansMatchNumeric) {
  std::mt19937 rng(10);
  const GnssFactor g2(Key(0), VariableKind::Se2, Eigen::Vector2d(1, 2), Eigen::Vector2d(0.5, -0.3),
                      Eigen::Matrix2d::Identity());
  EXPECT_LT(jacobianError(g2, {randomVariable(VariableKind::Se2, rng, Key(0))}), 1e-6);
  const GnssFactor g3(Key(0), VariableKind::Se3, Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(0.5, -0.3, 1.2),
                      Eigen::Matrix3d::Identity());
  EXPECT_LT(jacobianError(g3, {randomVariable(VariableKind::Se3, rng, Key(0))}), 1e-6);
}

TEST(Factors, GnssLeverArmIsAppliedInTheBodyFrame) {
  // Base at (10, 0) facing +y: an antenna 1 m ahead is at (10, 1).
  const GnssFactor g(Key(0), VariableKind::Se2, Eigen::Vector2d(10, 1), Eigen::Vector2d(1, 0),
                     Eigen::Matrix2d::Identity());
  const Variable v = Variable::makeSe2(Key(0), 10, 0, M_PI / 2);
  VariableRefs refs{&v};
  EXPECT_LT(g.residual(refs).norm(), 1e-12);
}

TEST(Factors, Se3RetractionKeepsRotationsOrthonormal) {
  Variable v = Variable::makeSe3(Key(0), Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity());
  std::mt19937 rng(3);
  std::normal_distribution<double> n(0, 0.5);
  for (int i = 0; i < 10000; ++i) {
    const double d[6] = {n(rng), n(rng), n(rng), n(rng), n(rng), n(rng)};
    v.retract(d);
  }
  const Eigen::Matrix3d R = v.q.toRotationMatrix();
  EXPECT_LT((R * R.transpose() - Eigen::Matrix3d::Identity()).norm(), 1e-12);
  EXPECT_NEAR(R.determinant(), 1.0, 1e-12);
}

TEST(Factors, KeysKeepRobotNamespacesApart) {
  const Key a(5, 'a'), b(5, 'b');
  EXPECT_NE(a, b);
  EXPECT_EQ(a.index(), 5u);
  EXPECT_EQ(b.robot(), 'b');
  EXPECT_EQ(a.str(), "a:5");
  EXPECT_EQ(Key(5).str(), "5");
  PoseGraph g;
  g.addVariable(Variable::makeSe2(a, 0, 0, 0));
  EXPECT_NO_THROW(g.addVariable(Variable::makeSe2(b, 0, 0, 0)));
}

}  // namespace
}  // namespace slamnav::backend

namespace slamnav::backend {
namespace {

/// An extension-point factor like the IMU ones will be: SE(3) poses plus a
/// Euclidean velocity, r = v·dt − (t_b − t_a). Only the Factor interface is used.
class ConstantVelocityFactor : public Factor {
 public:
  ConstantVelocityFactor(Key a, Key b, Key v, double dt)
      : Factor({a, b, v}, Information(Eigen::Matrix3d::Identity() * 100), FactorRole::Imu), dt_(dt) {}
  const char* typeName() const override { return "CONST_VEL"; }
  VariableKind expectedKind(std::size_t i) const override { return i == 2 ? VariableKind::Euclidean : VariableKind::Se3; }
  Residual residual(const VariableRefs& x) const override { return x[2]->vec * dt_ - (x[1]->t - x[0]->t); }
  void linearize(const VariableRefs& x, Linearization& out) const override {
    out.r = residual(x);
    out.J[0].setZero(3, 6);
    out.J[0].leftCols<3>().setIdentity();
    out.J[1].setZero(3, 6);
    out.J[1].leftCols<3>() = -Eigen::Matrix3d::Identity();
    out.J[2] = Eigen::Matrix3d::Identity() * dt_;
  }

 private:
  double dt_;
};

TEST(Factors, CustomFactorWithEuclideanVariableOptimises) {
  PoseGraph g;
  g.addVariable(Variable::makeSe3(Key(0), Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity(), true));
  g.addVariable(Variable::makeSe3(Key(1), Eigen::Vector3d(2, 0, 0), Eigen::Quaterniond::Identity(), true));
  g.addVariable(Variable::makeEuclidean(Key(0, 'v'), Eigen::Vector3d::Zero()));
  const auto f = std::make_shared<ConstantVelocityFactor>(Key(0), Key(1), Key(0, 'v'), 0.5);
  EXPECT_LT(jacobianError(*f, {g.variables()[0], g.variables()[1], g.variables()[2]}), 1e-6);
  g.addFactor(f);
  const OptimizeResult r = optimize(g, OptimizerParams{});
  EXPECT_TRUE(converged(r.termination));
  EXPECT_LT((r.values[2].vec - Eigen::Vector3d(4, 0, 0)).norm(), 1e-6);  // 2 m in 0.5 s
}

}  // namespace
}  // namespace slamnav::backend
