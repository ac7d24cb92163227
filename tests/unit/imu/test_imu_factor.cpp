// ImuFactor in the back end: Jacobians against numeric differences through
// Variable::retract, and an optimisation that recovers keyframe j from i.
#include <gtest/gtest.h>

#include "TrueMotion.h"
#include "slamnav/backend/Optimizer.h"
#include "slamnav/imu/ImuFactor.h"
#include "slamnav/imu/ImuPreintegrator.h"

using namespace slamnav;
using namespace slamnav::imu;
using slamnav::imu::test::TrueMotion;

namespace {

struct Scene {
  TrueMotion m;
  ImuNoiseParams noise;
  ImuBias bias{{0.01, -0.02, 0.01}, {0.05, 0.1, -0.05}};
  ImuFactorKeys keys{backend::Key(0), backend::Key(1), backend::Key(2),
                     backend::Key(3), backend::Key(4), backend::Key(5)};
  std::vector<backend::Variable> vars;
  std::shared_ptr<ImuFactor> factor;
  Eigen::Vector3d lever;

  /// The true motion is the IMU point's; the pose variables are the base, `lever` from it.
  explicit Scene(const Eigen::Vector3d& lever_base_imu = Eigen::Vector3d::Zero()) : lever(lever_base_imu) {
    ImuPreintegrator p(noise, ImuParams{}, bias);
    for (const auto& s : m.samples(0.005, 200, bias)) p.add(s);
    factor = std::make_shared<ImuFactor>(keys, p.preintegrated(), noise, m.gravity_mps2, lever);
    addEnd(m.start, keys.pose_i, keys.vel_i, keys.bias_i, true);
    addEnd(m.at(1.0), keys.pose_j, keys.vel_j, keys.bias_j, false);
  }
  void addEnd(const NavState& s, backend::Key pose, backend::Key vel, backend::Key b, bool fixed) {
    Eigen::VectorXd bv(6);
    bv << bias.gyro_radps, bias.accel_mps2;
    vars.push_back(
        backend::Variable::makeSe3(pose, s.p_w_b - s.R_w_b * lever, Eigen::Quaterniond(s.R_w_b), fixed));
    vars.push_back(backend::Variable::makeEuclidean(vel, s.v_w_b, fixed));
    vars.push_back(backend::Variable::makeEuclidean(b, bv, fixed));
  }
  backend::VariableRefs refs(const std::vector<backend::Variable>& v) const {
    backend::VariableRefs r{};
    for (std::size_t i = 0; i < 6; ++i) r[i] = &v[i];
    return r;
  }
};

}  // namespace

void expectZeroAtTruthAndJacobiansMatchRetract(const Scene& s) {
  EXPECT_LT(s.factor->chi2(s.refs(s.vars)), 1e-3);
  std::vector<backend::Variable> x = s.vars;  // move j off the truth
  const double dj[6] = {0.1, -0.2, 0.05, 0.03, -0.02, 0.04};
  x[3].retract(dj);
  backend::Linearization L;
  s.factor->linearize(s.refs(x), L);
  const double h = 1e-6;
  for (std::size_t k = 0; k < 6; ++k) {
    ASSERT_EQ(L.J[k].rows(), 15);
    ASSERT_EQ(L.J[k].cols(), x[k].dim());
    for (int c = 0; c < x[k].dim(); ++c) {
      std::vector<double> d(x[k].dim(), 0.0);
      auto xp = x, xm = x;
      d[c] = h;
      xp[k].retract(d.data());
      d[c] = -h;
      xm[k].retract(d.data());
      const Eigen::VectorXd num = (s.factor->residual(s.refs(xp)) - s.factor->residual(s.refs(xm))) / (2 * h);
      EXPECT_LT((num - L.J[k].col(c)).cwiseAbs().maxCoeff(), 1e-5) << "variable " << k << " column " << c;
    }
  }
}

TEST(ImuFactor, ZeroAtTruthAndJacobiansMatchRetract) { expectZeroAtTruthAndJacobiansMatchRetract(Scene()); }

TEST(ImuFactor, LeverArmZeroAtTruthAndJacobiansMatchRetract) {
  expectZeroAtTruthAndJacobiansMatchRetract(Scene(Eigen::Vector3d(0.1, 0.05, 1.2)));
}

TEST(ImuFactor, LeverArmIgnoredIsInconsistent) {
  // The same base poses with the factor told the IMU is at the base origin: the mast's swing
  // (0.5 rad/s about x, y over 1 s at 1.2 m) shows up as a large residual.
  const Scene with(Eigen::Vector3d(0.1, 0.05, 1.2));
  Scene without;
  without.vars = with.vars;
  EXPECT_LT(with.factor->chi2(with.refs(with.vars)), 1e-3);
  EXPECT_GT(without.factor->chi2(without.refs(without.vars)), 1e3);
}

TEST(ImuFactor, OptimizerRecoversKeyframeJ) {
  Scene s;
  backend::PoseGraph g;
  std::vector<backend::Variable> x = s.vars;
  const double dp[6] = {0.3, -0.2, 0.1, 0.05, -0.04, 0.03};
  const double dv[3] = {0.2, 0.1, -0.1};
  x[3].retract(dp);
  x[4].retract(dv);
  for (const auto& v : x) g.addVariable(v);
  g.addFactor(s.factor);
  const backend::OptimizeResult r = backend::optimize(g, backend::OptimizerParams{});
  ASSERT_TRUE(backend::converged(r.termination)) << backend::terminationName(r.termination);
  const NavState truth = s.m.at(1.0);
  const auto& pose = r.values[g.indexOf(s.keys.pose_j)];
  EXPECT_LT((pose.t - truth.p_w_b).norm(), 1e-4);
  EXPECT_LT(logSO3(pose.q.toRotationMatrix().transpose() * truth.R_w_b).norm(), 1e-6);
  EXPECT_LT((r.values[g.indexOf(s.keys.vel_j)].vec - truth.v_w_b).norm(), 1e-4);
}
