// MatchTarget's radius-bounded k-d tree queries against brute force: the
// nearest point within the pairing distance (or none), and normals from the
// neighbours within normal_radius_m only.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <nanoflann.hpp>
#include <optional>
#include <random>
#include <thread>

#include "CarmenLog.h"
#include "slamnav/odometry/MatchTarget.h"
#include "slamnav/odometry/ScanPreprocessor.h"

using namespace slamnav::odometry;
using namespace slamnav::odometry::test;

namespace {
Points2 randomCloud(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-5.0, 5.0);
  Points2 pts;
  for (std::size_t i = 0; i < n; ++i) pts.emplace_back(u(rng), u(rng));
  return pts;
}
}  // namespace

TEST(MatchTarget, NearestWithinRadiusMatchesBruteForce) {
  const Points2 pts = randomCloud(2000, 7);
  const MatchTarget target(pts, 0.5);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-6.0, 6.0);
  std::size_t found = 0, none = 0;
  for (int q = 0; q < 2000; ++q) {
    const Eigen::Vector2d p(u(rng), u(rng));
    for (const double radius : {0.02, 0.1, 0.5}) {
      double best = INFINITY;
      std::size_t best_i = 0;
      for (std::size_t i = 0; i < pts.size(); ++i)
        if ((pts[i] - p).squaredNorm() < best) best = (pts[i] - p).squaredNorm(), best_i = i;
      const auto nb = target.nearest(p, radius);
      if (best <= radius * radius) {
        ASSERT_TRUE(nb.has_value()) << "radius " << radius;
        EXPECT_EQ(nb->index, best_i);
        EXPECT_DOUBLE_EQ(nb->distance2, best);
        ++found;
      } else {
        EXPECT_FALSE(nb.has_value()) << "radius " << radius << " nearest at " << std::sqrt(best);
        ++none;
      }
    }
  }
  // Both branches were exercised.
  EXPECT_GT(found, 500u);
  EXPECT_GT(none, 500u);
}

TEST(MatchTarget, PointExactlyAtTheRadiusStillPairs) {
  const MatchTarget target(Points2{{0.0, 0.0}, {10.0, 0.0}, {0.0, 10.0}}, 0.5);
  const auto nb = target.nearest(Eigen::Vector2d(0.25, 0.0), 0.25);
  ASSERT_TRUE(nb.has_value());
  EXPECT_EQ(nb->index, 0u);
  EXPECT_FALSE(target.nearest(Eigen::Vector2d(0.2501, 0.0), 0.25).has_value());
}

TEST(MatchTarget, NormalsUseOnlyNeighboursWithinTheRadius) {
  // A wall along x sampled every 5 cm, plus isolated points 2 m away from it.
  Points2 pts;
  for (int i = 0; i <= 100; ++i) pts.emplace_back(0.05 * i, 0.0);
  pts.emplace_back(2.5, 2.0);
  pts.emplace_back(2.5, -2.0);
  const MatchTarget target(pts, 0.3);
  for (int i = 0; i <= 100; ++i) {
    ASSERT_TRUE(target.hasNormal(std::size_t(i))) << i;
    EXPECT_NEAR(std::abs(target.normal(std::size_t(i)).y()), 1.0, 1e-9) << i;
  }
  // Their nearest neighbours lie beyond the radius: no normal, not a wrong one.
  EXPECT_FALSE(target.hasNormal(101));
  EXPECT_FALSE(target.hasNormal(102));
}

// The grid index must answer exactly like the k-d tree it replaced (nanoflann,
// leaf size 10, radius-bounded): same nearest point, same squared distance bit
// for bit, same normals, on a real map (40 merged Intel scans at the ground
// truth, voxel 5 cm: walls, clutter, far returns) and on queries off the map.
namespace {
struct Cloud {
  const Points2* pts;
  std::size_t kdtree_get_point_count() const { return pts->size(); }
  double kdtree_get_pt(std::size_t i, std::size_t d) const { return (*pts)[i][int(d)]; }
  template <class B>
  bool kdtree_get_bbox(B&) const { return false; }
};
using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Cloud>, Cloud, 2, std::size_t>;

Points2 intelMap() {
  const std::string dir = std::string(SLAMNAV_SHARED_DATASETS) + "/carmen/";
  const auto scans = readFlaser(dir + "intel.log.gz", 40);
  const auto gt = readTum(dir + "intel.gt.tum");
  Points2 all;
  for (const auto& s : scans) {
    const slamnav::common::Pose2 T = gt.at(s.stamp_s);
    for (const auto& p : preprocessScan(toPolar(s), PreprocessParams{})) all.push_back(T * p);
  }
  return voxelDownsample(all, 0.05);
}

// The normal MatchTarget computed before the grid index: PCA of the k nearest
// within the radius, from nanoflann.
Eigen::Vector2d referenceNormal(const Points2& pts, const Tree& tree, std::size_t i, double radius_m, std::size_t k) {
  std::vector<std::size_t> idx(k);
  std::vector<double> d2(k);
  nanoflann::KNNResultSet<double, std::size_t> rs(k);
  rs.init(idx.data(), d2.data());
  d2[k - 1] = std::nextafter(radius_m * radius_m, 1e300);
  tree.findNeighbors(rs, pts[i].data(), nanoflann::SearchParams(32, 0, true));
  const std::size_t n = rs.size();
  if (n < 3) return Eigen::Vector2d::Zero();
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (std::size_t j = 0; j < n; ++j) mean += pts[idx[j]];
  mean /= double(n);
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (std::size_t j = 0; j < n; ++j) {
    const Eigen::Vector2d d = pts[idx[j]] - mean;
    cov += d * d.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(cov);
  if (es.eigenvalues()(1) <= 0 || es.eigenvalues()(0) > 0.1 * es.eigenvalues()(1)) return Eigen::Vector2d::Zero();
  return es.eigenvectors().col(0).normalized();
}
}  // namespace

TEST(MatchTarget, GridIndexAnswersLikeTheKdTreeOnARealMap) {
  const Points2 pts = intelMap();
  ASSERT_GT(pts.size(), 2000u);
  const MatchTarget target(pts, 0.5);
  const Cloud cloud{&pts};
  Tree tree(2, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10));
  tree.buildIndex();
  std::size_t normals = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const Eigen::Vector2d ref = referenceNormal(pts, tree, i, 0.5, 8);
    ASSERT_EQ(target.normal(i).x(), ref.x()) << i;  // bit for bit
    ASSERT_EQ(target.normal(i).y(), ref.y()) << i;
    normals += target.hasNormal(i);
  }
  EXPECT_GT(normals, pts.size() / 2);
  // Queries: every map point moved by up to 1.5 m (near, far and off-map).
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  std::size_t found = 0, none = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const Eigen::Vector2d q = pts[i] + Eigen::Vector2d(u(rng), u(rng));
    for (const double radius : {0.05, 0.3, 1.0, 2.0}) {
      struct Within {
        double worst;
        std::size_t index = 0;
        bool found = false;
        std::size_t size() const { return found ? 1 : 0; }
        bool full() const { return true; }
        bool addPoint(double d2, std::size_t j) {
          if (d2 < worst) worst = d2, index = j, found = true;
          return true;
        }
        double worstDist() const { return worst; }
      } rs{std::nextafter(radius * radius, 1e300)};
      tree.findNeighbors(rs, q.data(), nanoflann::SearchParams(32, 0, false));
      const auto nb = target.nearest(q, radius);
      ASSERT_EQ(nb.has_value(), rs.found) << i << " radius " << radius;
      if (!nb) {
        ++none;
        continue;
      }
      ++found;
      ASSERT_EQ(nb->index, rs.index) << i << " radius " << radius;
      ASSERT_EQ(nb->distance2, rs.worst) << i << " radius " << radius;
    }
  }
  EXPECT_GT(found, 1000u);
  EXPECT_GT(none, 1000u);
}

TEST(MatchTarget, FarQueriesAndSparseOutliersStayExact) {
  // A dense wall plus points hundreds of metres away (a diverged scan): the
  // grid coarsens to bound its memory and still answers exactly.
  Points2 pts;
  for (int i = 0; i < 400; ++i) pts.emplace_back(0.05 * i, 0.0);
  pts.emplace_back(900.0, -700.0);
  pts.emplace_back(-500.0, 800.0);
  const MatchTarget target(pts, 0.3);
  auto brute = [&](const Eigen::Vector2d& q, double r) -> std::optional<std::size_t> {
    double best = std::nextafter(r * r, 1e300);
    std::optional<std::size_t> b;
    for (std::size_t i = 0; i < pts.size(); ++i)
      if ((pts[i] - q).squaredNorm() < best) best = (pts[i] - q).squaredNorm(), b = i;
    return b;
  };
  for (const Eigen::Vector2d q : {Eigen::Vector2d(10.02, 0.3), Eigen::Vector2d(899.5, -700.2),
                                  Eigen::Vector2d(-2000.0, 5000.0), Eigen::Vector2d(-500.0, 799.0),
                                  Eigen::Vector2d(25.0, 0.0), Eigen::Vector2d(1e12, -1e12)})
    for (const double r : {0.1, 1.0, 3.0, 50.0}) {
      const auto nb = target.nearest(q, r);
      const auto b = brute(q, r);
      ASSERT_EQ(nb.has_value(), b.has_value()) << q.transpose() << " r " << r;
      if (nb) EXPECT_EQ(nb->index, *b) << q.transpose() << " r " << r;
    }
  EXPECT_FALSE(target.nearest(Eigen::Vector2d(std::nan(""), 0.0), 1.0).has_value());
}

// Normals on demand (the points-only constructor) are the ones computed up
// front (the constructor with normals, all NaN), bit for bit, on the real map;
// only the touched points are computed; two threads asking for the same
// normals at once get the same values.
TEST(MatchTarget, LazyNormalsEqualUpFrontNormals) {
  const Points2 pts = intelMap();
  const MatchTarget eager(pts, std::vector<Eigen::Vector2d>(pts.size(), Eigen::Vector2d::Constant(std::nan(""))), 0.5);
  EXPECT_EQ(eager.normalsComputed(), pts.size());
  const MatchTarget lazy(pts, 0.5);
  EXPECT_EQ(lazy.normalsComputed(), 0u);
  std::size_t asked = 0;
  for (std::size_t i = 0; i < pts.size(); i += 7, ++asked) {
    ASSERT_EQ(lazy.normal(i).x(), eager.normal(i).x()) << i;
    ASSERT_EQ(lazy.normal(i).y(), eager.normal(i).y()) << i;
    ASSERT_EQ(lazy.hasNormal(i), eager.hasNormal(i)) << i;
  }
  EXPECT_EQ(lazy.normalsComputed(), asked);

  const MatchTarget shared(pts, 0.5);
  std::vector<Eigen::Vector2d> a(pts.size()), b(pts.size());
  std::thread ta([&] { for (std::size_t i = 0; i < pts.size(); ++i) a[i] = shared.normal(i); });
  std::thread tb([&] { for (std::size_t i = pts.size(); i-- > 0;) b[i] = shared.normal(i); });
  ta.join(), tb.join();
  EXPECT_EQ(shared.normalsComputed(), pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    ASSERT_EQ(a[i], eager.normal(i)) << i;
    ASSERT_EQ(b[i], eager.normal(i)) << i;
    ASSERT_EQ(shared.normal(i), eager.normal(i)) << i;
  }
}
