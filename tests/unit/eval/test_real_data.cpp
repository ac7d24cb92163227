// Real data: the ACES ground truth, its simulated odometry and the benchmark's
// relations file.
#include <gtest/gtest.h>
#include <zlib.h>

#include <sstream>

#include "slamnav/eval/AbsoluteTrajectoryError.h"
#include "slamnav/eval/Relations.h"
#include "slamnav/eval/TumFile.h"

using namespace slamnav;

namespace {
const std::string kData = SLAMNAV_SHARED_DATASETS;

// Tiny CARMEN reader: the odometry pose (x y theta after the ranges) and the
// ipc_timestamp (the field after odom_theta) of every FLASER line.
eval::Trajectory flaserOdometry(const std::string& path) {
  gzFile f = gzopen(path.c_str(), "rb");
  EXPECT_NE(f, nullptr) << path;
  eval::Trajectory t;
  std::string line;
  char buf[65536];
  while (gzgets(f, buf, sizeof buf)) {
    std::istringstream ss(buf);
    std::string tag;
    int n = 0;
    if (!(ss >> tag) || tag != "FLASER" || !(ss >> n)) continue;
    double v = 0, x, y, th, ox, oy, oth, stamp;
    for (int i = 0; i < n; ++i) ss >> v;
    ss >> x >> y >> th >> ox >> oy >> oth >> stamp;
    t.appendPlanar(stamp, common::Pose2(x, y, th));
  }
  gzclose(f);
  return t;
}
}  // namespace

TEST(RealData, AcesGroundTruthAgainstItselfIsZero) {
  const auto gt = eval::readTum(kData + "/carmen/aces.gt.tum");
  ASSERT_EQ(gt.size(), 440u);
  const auto r = eval::computeAte(gt, gt, {});
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.pairs.size(), 440u);
  EXPECT_LT(r.translation_m.rmse, 1e-9);
}

TEST(RealData, AcesOdometryAteMatchesTheReadme) {
  const auto gt = eval::readTum(kData + "/carmen/aces.gt.tum");
  const auto odom = flaserOdometry(kData + "/carmen/aces.log.gz");
  ASSERT_EQ(odom.size(), 440u);
  const auto r = eval::computeAte(odom, gt, {});
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.pairs.size(), 440u);
  EXPECT_NEAR(r.translation_m.rmse, 20.3, 0.1);  // datasets/README.md
  RecordProperty("aces_odometry_ate_m", std::to_string(r.translation_m.rmse));
}

TEST(RealData, RelationsAgainstTheirGroundTruthAreSmall) {
  const auto gt = eval::readTum(kData + "/radish/aces.gt.tum");
  const auto rel = eval::readRelations(kData + "/radish/aces.relations");
  ASSERT_EQ(rel.size(), 1279u);
  const auto r = eval::computeRelationsError(gt, rel, {1e-4, 2.0});
  std::printf("relations vs radish/aces.gt.tum: %zu used, %zu missed, %.4f +- %.4f m, %.3f +- %.3f deg\n", r.used,
              r.missed, r.translation_m.mean, r.translation_m.std, r.rotation_deg.mean, r.rotation_deg.std);
  // The ground truth holds 440 of the 7374 scans: only 3 relations have both
  // stamps in it, the others need interpolation over gaps of about a second.
  EXPECT_GT(r.used, 300u);
  EXPECT_EQ(r.used + r.missed, 1279u);
  EXPECT_LT(r.translation_m.mean, 0.10);
  EXPECT_LT(r.rotation_deg.mean, 5.0);
  const auto exact = eval::computeRelationsError(gt, rel, {1e-4, 1e-3});
  std::printf("exact stamps only: %zu used, %.4f +- %.4f m, %.3f +- %.3f deg\n", exact.used,
              exact.translation_m.mean, exact.translation_m.std, exact.rotation_deg.mean, exact.rotation_deg.std);
  EXPECT_EQ(exact.used, 3u);
  EXPECT_LT(exact.translation_m.max, 0.10);
  EXPECT_LT(exact.rotation_deg.max, 2.0);
}
