// IncrementalCholesky: after every partial update (new variables, loop edges,
// re-linearised factors) L Lᵀ equals H in the factor's order, the solution
// equals a dense solve, and covariances equal the dense inverse.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

#include "slamnav/backend/IncrementalCholesky.h"

namespace slamnav::backend {
namespace {

struct TestFactor {
  int a, b;
  Eigen::MatrixXd Ja, Jb;  ///< 3 × dim
  Eigen::Vector3d r;
};

class Problem {
 public:
  explicit Problem(unsigned seed, EliminationMode mode = EliminationMode::Cliques, int relax = 2)
      : chol_(mode), rng_(seed) {
    chol_.setRelaxRows(relax);
  }

  int addVariable(int dim, bool held) {
    dims_.push_back(dim);
    held_.push_back(held);
    chol_.addVariable(dim, held);
    return static_cast<int>(dims_.size()) - 1;
  }
  void addFactor(int a, int b) {
    factors_.push_back({a, b, random(3, dims_[a]), random(3, dims_[b]), random(3, 1)});
    chol_.addEdge(a, b);
  }
  /// A re-linearisation: new Jacobians and residual for factor f.
  void change(std::size_t f) {
    factors_[f].Ja = random(3, dims_[factors_[f].a]);
    factors_[f].Jb = random(3, dims_[factors_[f].b]);
    factors_[f].r = random(3, 1);
  }
  const TestFactor& factor(std::size_t f) const { return factors_[f]; }
  std::size_t factors() const { return factors_.size(); }

  IncrementalCholesky::Assemble assemble() const {
    return [this](int j, ColumnAccumulator& acc) {
      Eigen::Map<Eigen::VectorXd> b(acc.rhs(), dims_[j]);
      if (double* p = acc.block(j)) Eigen::Map<Eigen::MatrixXd>(p, dims_[j], dims_[j]) += kDamping * Eigen::MatrixXd::Identity(dims_[j], dims_[j]);
      for (const TestFactor& f : factors_) {
        if (f.a != j && f.b != j) continue;
        const Eigen::MatrixXd& Jj = f.a == j ? f.Ja : f.Jb;
        b -= Jj.transpose() * f.r;
        for (auto [v, J] : {std::pair<int, const Eigen::MatrixXd*>{f.a, &f.Ja}, {f.b, &f.Jb}})
          if (double* p = acc.block(v)) Eigen::Map<Eigen::MatrixXd>(p, dims_[v], dims_[j]) += J->transpose() * Jj;
      }
    };
  }

  /// Dense H and b over `order` (free variables only).
  void dense(const std::vector<int>& order, Eigen::MatrixXd& H, Eigen::VectorXd& b) const {
    std::vector<int> off(dims_.size(), -1);
    int n = 0;
    for (int v : order) {
      off[v] = n;
      n += dims_[v];
    }
    H = Eigen::MatrixXd::Zero(n, n);
    b = Eigen::VectorXd::Zero(n);
    for (int v : order) H.block(off[v], off[v], dims_[v], dims_[v]) += kDamping * Eigen::MatrixXd::Identity(dims_[v], dims_[v]);
    for (const TestFactor& f : factors_) {
      const int va[2] = {f.a, f.b};
      const Eigen::MatrixXd* J[2] = {&f.Ja, &f.Jb};
      for (int x = 0; x < 2; ++x) {
        if (off[va[x]] < 0) continue;
        b.segment(off[va[x]], dims_[va[x]]) -= J[x]->transpose() * f.r;
        for (int y = 0; y < 2; ++y)
          if (off[va[y]] >= 0)
            H.block(off[va[x]], off[va[y]], dims_[va[x]], dims_[va[y]]) += J[x]->transpose() * *J[y];
      }
    }
  }

  IncrementalCholesky chol_;
  std::vector<int> dims_;
  std::vector<bool> held_;

 private:
  static constexpr double kDamping = 1e-3;  // keeps H positive definite whatever the random Jacobians
  Eigen::MatrixXd random(int r, int c) {
    std::normal_distribution<double> n01;
    Eigen::MatrixXd m(r, c);
    for (int i = 0; i < r * c; ++i) m.data()[i] = n01(rng_);
    return m;
  }
  std::mt19937 rng_;
  std::vector<TestFactor> factors_;
};

/// L Lᵀ = H and Δ = H⁻¹ b over the current order.
void expectConsistent(Problem& p, std::vector<Eigen::VectorXd>& delta) {
  std::vector<int> order;
  const Eigen::MatrixXd L = p.chol_.denseFactor(&order);
  Eigen::MatrixXd H;
  Eigen::VectorXd b;
  p.dense(order, H, b);
  ASSERT_EQ(L.rows(), H.rows());
  EXPECT_LT((L * L.transpose() - H).norm(), 1e-9 * H.norm());
  EXPECT_LT((L - Eigen::MatrixXd(L.triangularView<Eigen::Lower>())).norm(), 1e-12);
  p.chol_.backSubstitute(delta, 0.0);
  const Eigen::VectorXd x = H.ldlt().solve(b);
  int off = 0;
  for (int v : order) {
    EXPECT_LT((delta[v] - x.segment(off, p.dims_[v])).norm(), 1e-7 * (1 + x.norm())) << "variable " << v;
    off += p.dims_[v];
  }
}

struct ModeCase {
  EliminationMode mode;
  int relax;
};
const ModeCase kModes[] = {{EliminationMode::Cliques, 2}, {EliminationMode::Cliques, 0},
                           {EliminationMode::Cliques, 50}, {EliminationMode::Columns, 0}};

TEST(IncrementalCholesky, PartialUpdatesMatchADenseFactorisationThroughLoopsAndRelinearisation) {
  // Every mode: cliques with the default relaxation, fundamental supernodes only, very relaxed
  // (large cliques, many explicit zeros), and per-column left-looking.
  for (const ModeCase& mc : kModes)
  for (unsigned seed : {1u, 2u, 3u}) {
    SCOPED_TRACE(::testing::Message() << "mode " << static_cast<int>(mc.mode) << " relax " << mc.relax << " seed " << seed);
    Problem p(seed, mc.mode, mc.relax);
    std::mt19937 rng(seed + 100);
    std::vector<Eigen::VectorXd> delta;
    p.addVariable(3, /*held=*/true);
    for (int i = 1; i < 60; ++i) {
      const int dim = seed == 3 && i % 4 == 0 ? 6 : 3;  // seed 3 mixes block sizes
      p.addVariable(dim, false);
      delta.resize(p.dims_.size());
      for (auto& d : delta)
        if (d.size() == 0) d.setZero(3);
      delta.back().setZero(dim);
      p.addFactor(i - 1, i);
      std::vector<int> changed{i - 1, i}, last{i - 1, i};
      if (i % 7 == 0) {  // a loop closure to a random earlier pose
        const int j = std::uniform_int_distribution<int>(0, i - 2)(rng);
        p.addFactor(j, i);
        changed.push_back(j);
        last.push_back(j);
      }
      if (i % 5 == 0) {  // re-linearise a random old factor
        const std::size_t f = std::uniform_int_distribution<std::size_t>(0, p.factors() - 2)(rng);
        p.change(f);
        changed.push_back(p.factor(f).a);
        changed.push_back(p.factor(f).b);
      }
      ASSERT_TRUE(p.chol_.update(changed, last, p.assemble()));
      expectConsistent(p, delta);
      if (::testing::Test::HasFailure()) return;
    }
    ASSERT_TRUE(p.chol_.updateAll({}, p.assemble()));
    expectConsistent(p, delta);
  }
}

TEST(IncrementalCholesky, OdometryUpdatesReEliminateABoundedNumberOfColumns) {
  Problem p(7);
  p.addVariable(3, true);
  std::size_t worst = 0;
  for (int i = 1; i < 400; ++i) {
    p.addVariable(3, false);
    p.addFactor(i - 1, i);
    if (i % 50 == 0) p.addFactor(i - 10, i);  // local loop closures
    ASSERT_TRUE(p.chol_.update({i - 1, i}, {i - 1, i}, p.assemble()));
    if (i > 20 && i % 50 != 0) worst = std::max(worst, p.chol_.stats().columns);
  }
  EXPECT_LE(worst, 15u);  // independent of the 400 variables
}

TEST(IncrementalCholesky, CliquesReattachUntouchedSubtreesThroughTheirCachedUpdates) {
  // A long chain with local loops, then one loop to the far past: the untouched subtrees are
  // re-attached (orphans), never re-eliminated, and the factor stays exact.
  Problem p(21);
  std::vector<Eigen::VectorXd> delta(1, Eigen::VectorXd::Zero(3));
  p.addVariable(3, true);
  std::size_t orphans = 0;
  for (int i = 1; i < 200; ++i) {
    p.addVariable(3, false);
    delta.push_back(Eigen::VectorXd::Zero(3));
    p.addFactor(i - 1, i);
    std::vector<int> changed{i - 1, i};
    if (i % 10 == 0) {
      p.addFactor(i - 7, i);
      changed.push_back(i - 7);
    }
    ASSERT_TRUE(p.chol_.update(changed, changed, p.assemble()));
    orphans += p.chol_.stats().orphans;
  }
  p.addFactor(5, 199);
  ASSERT_TRUE(p.chol_.update({5, 199}, {5, 199}, p.assemble()));
  EXPECT_LT(p.chol_.stats().columns, 199u);
  EXPECT_GT(p.chol_.stats().orphans, 0u);
  EXPECT_GT(orphans, 100u);
  EXPECT_GT(p.chol_.cliqueCount(), 0u);
  expectConsistent(p, delta);
}

TEST(IncrementalCholesky, CovarianceEqualsTheDenseInverse) {
  for (const ModeCase& mc : kModes) {
  SCOPED_TRACE(::testing::Message() << "mode " << static_cast<int>(mc.mode) << " relax " << mc.relax);
  Problem p(11, mc.mode, mc.relax);
  p.addVariable(3, true);
  for (int i = 1; i < 30; ++i) {
    p.addVariable(3, false);
    p.addFactor(i - 1, i);
    std::vector<int> changed{i - 1, i};
    if (i % 6 == 0) {
      p.addFactor(i - 5, i);
      changed.push_back(i - 5);
    }
    ASSERT_TRUE(p.chol_.update(changed, {i}, p.assemble()));
  }
  std::vector<int> order;
  p.chol_.denseFactor(&order);
  Eigen::MatrixXd H;
  Eigen::VectorXd b;
  p.dense(order, H, b);
  const Eigen::MatrixXd inv = H.inverse();
  const std::vector<int> vars{3, 17, 0, 29};
  const Eigen::MatrixXd cov = p.chol_.covariance(vars);
  std::vector<int> off(p.dims_.size(), -1);
  for (std::size_t k = 0, o = 0; k < order.size(); ++k, o += 3) off[order[k]] = static_cast<int>(o);
  for (std::size_t r = 0; r < vars.size(); ++r)
    for (std::size_t c = 0; c < vars.size(); ++c) {
      const Eigen::Matrix3d got = cov.block<3, 3>(3 * r, 3 * c);
      const Eigen::Matrix3d want = off[vars[r]] < 0 || off[vars[c]] < 0
                                       ? Eigen::Matrix3d::Zero()
                                       : Eigen::Matrix3d(inv.block<3, 3>(off[vars[r]], off[vars[c]]));
      EXPECT_LT((got - want).norm(), 1e-9 * (1 + want.norm())) << vars[r] << "," << vars[c];
    }
  }
}

}  // namespace
}  // namespace slamnav::backend
