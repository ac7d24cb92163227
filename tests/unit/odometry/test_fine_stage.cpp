// Coarse-to-fine pairing ([matcher] fine_correspondence_m, FineStageMatcher.h) on
// real scans: CARMEN Seattle, simulated odometry with 2 s between scans, so the
// odometry's adaptive pairing distance is wide. Where the scan sees mostly what
// the local map does not hold yet (the far wall of the junction at scan 64, the
// new corridor at the corner at scan 84) the wide pairing converges rotated; the
// fine stage from that pose recovers the ground truth's heading increment.
#include <gtest/gtest.h>

#include <cmath>

#include "CarmenLog.h"
#include "SyntheticWorld.h"
#include "slamnav/config/Loader.h"
#include "slamnav/odometry/FineStageMatcher.h"
#include "slamnav/odometry/LidarOdometry.h"
#include "slamnav/odometry/ScanPreprocessor.h"

namespace {
using namespace slamnav;
using namespace slamnav::odometry;
const std::string kShared = SLAMNAV_SHARED_DATASETS;
const std::string kIni = std::string(SLAMNAV_SOURCE_DIR) + "/ini/slam-2d.ini";
constexpr double kDeg = M_PI / 180.0;

struct YawErrors {
  double at64_deg = 0, at84_deg = 0;  ///< heading increment error vs the ground truth
  double max_deg = 0;                 ///< over scans 1..100 (printed; scan 96, 98 points, stays ~2.5 deg either way)
  double cum_abs_deg = 0;             ///< |accumulated heading error| at scan 100
};

YawErrors runSeattle(double fine_m) {
  config::Loader loader(config::IniFile::load(kIni));
  const auto pre = loader.load<PreprocessParams>("preprocess");
  MatcherParams mp = loader.load<MatcherParams>("matcher");
  mp.fine_correspondence_m = fine_m;
  const auto op = loader.load<OdometryParams>("odometry");
  const auto scans = test::readFlaser(kShared + "/carmen/seattle.log.gz", 101);
  const auto gt_map = test::readTum(kShared + "/carmen/seattle.gt.tum");
  std::vector<common::Pose2> gt;
  for (const auto& [t, p] : gt_map) gt.push_back(p);
  LidarOdometry odo(op, mp);
  YawErrors e;
  common::Pose2 prev;
  double cum = 0;
  for (std::size_t i = 0; i < scans.size(); ++i) {
    std::optional<common::Pose2> inc;
    if (i > 0) inc = common::between(scans[i - 1].T_odom_base, scans[i].T_odom_base);
    const OdometryResult r = odo.registerFrame(preprocessScan(test::toPolar(scans[i]), pre), scans[i].stamp_s, inc);
    if (i > 0) {
      const double err =
          common::wrapAngle(common::between(prev, r.T_odom_base).yaw - common::between(gt[i - 1], gt[i]).yaw) / kDeg;
      cum += err;
      e.max_deg = std::max(e.max_deg, std::abs(err));
      if (i == 64) e.at64_deg = err;
      if (i == 84) e.at84_deg = err;
    }
    prev = r.T_odom_base;
  }
  e.cum_abs_deg = std::abs(cum);
  return e;
}
}  // namespace

TEST(FineStageMatcher, SeattleJunctionAndCornerKeepTheirHeading) {
  const YawErrors wide = runSeattle(0.0), fine = runSeattle(0.3);
  // Without the fine stage: the junction and the corner each turn the map by > 1.2 deg.
  EXPECT_GT(wide.at64_deg, 1.2);
  EXPECT_GT(wide.at84_deg, 1.2);
  EXPECT_GT(wide.cum_abs_deg, 3.0);
  // With it: both within 0.6 deg, and the heading drift over 100 scans (~80 m) small.
  EXPECT_LT(std::abs(fine.at64_deg), 0.6);
  EXPECT_LT(std::abs(fine.at84_deg), 0.6);
  EXPECT_LT(fine.cum_abs_deg, 1.5);
  std::printf("yaw increment error at 64 / 84, max, |accumulated| at 100 (deg): wide %.2f / %.2f, %.2f, %.2f; "
              "fine %.2f / %.2f, %.2f, %.2f\n",
              wide.at64_deg, wide.at84_deg, wide.max_deg, wide.cum_abs_deg, fine.at64_deg, fine.at84_deg, fine.max_deg,
              fine.cum_abs_deg);
}

TEST(FineStageMatcher, PairingAlreadyFineOrFailedCoarseGivesTheCoarseResult) {
  const Points2 scan = test::castScan(test::room(), common::Pose2(), 360, 2 * M_PI);
  const MatchTarget target(test::sampleWalls(test::room(), 0.05), 0.5);
  MatcherParams mp;
  const auto plain = makeScanMatcher(mp);
  mp.fine_correspondence_m = 0.3;
  const auto fine = makeScanMatcher(mp);
  EXPECT_EQ(fine->name(), "icp_point_to_line+fine");
  const common::Pose2 guess(0.05, -0.03, 1.0 * kDeg);
  // Pairing within the fine distance: one stage, the same result bit for bit.
  const MatchResult a = plain->match(scan, target, guess, 0.25), b = fine->match(scan, target, guess, 0.25);
  EXPECT_EQ(a.T_target_source.x, b.T_target_source.x);
  EXPECT_EQ(a.T_target_source.yaw, b.T_target_source.yaw);
  EXPECT_EQ(a.iterations, b.iterations);
  // Wide pairing: the known transform (identity) is recovered, both stages' iterations counted.
  const MatchResult c = plain->match(scan, target, guess, 1.0), d = fine->match(scan, target, guess, 1.0);
  ASSERT_TRUE(d.success());
  EXPECT_GT(d.iterations, c.iterations);
  EXPECT_LT(std::hypot(d.T_target_source.x, d.T_target_source.y), 1e-3);
  EXPECT_LT(std::abs(d.T_target_source.yaw), 1e-3);
  // A coarse failure (nothing to pair with) is returned as it is.
  const MatchResult far = fine->match(scan, target, common::Pose2(50, 50, 0), 1.0);
  EXPECT_FALSE(far.success());
}
