// Motion gating ([odometry] gate_*) on a real log: the first 1500 scans of
// radish ACES (70-309 s), where the robot stands still for 648 scans (wheel
// increment exactly zero). Gated scans are not matched (no local-map insertion,
// no keyframe) and take the wheel pose; standing ones follow the last registered
// scan; every scan still gets a pose with its own stamp, and the trajectory
// stays within the ground-truth bound of the ungated run.
#include <gtest/gtest.h>

#include <cmath>

#include "slamnav/config/Loader.h"
#include "slamnav/eval/AbsoluteTrajectoryError.h"
#include "slamnav/eval/TumFile.h"
#include "slamnav/slam/Slam2D.h"

#include "FeedLog.h"

namespace {
using namespace slamnav;
const std::string kShared = SLAMNAV_SHARED_DATASETS;
const std::string kIni = std::string(SLAMNAV_SOURCE_DIR) + "/ini/slam-2d.ini";
constexpr std::size_t kScans = 1500;

struct Mapped {
  std::vector<double> input_stamps;
  std::vector<slam::StampedPose2> trajectory;
  std::vector<slam::ScanRecord> records;
  slam::Slam2DStats stats;
  double ate_m = 0;
};

// gate_distance_m < 0: the shipped gate.
Mapped mapFragment(double gate_distance_m, double gate_angle_deg, bool use_wheel = true) {
  config::Loader loader(config::IniFile::load(kIni));
  const io::IngestParams ingest = io::loadIngestParams(loader);
  slam::Slam2DConfig cfg = slam::loadSlam2DConfig(loader);
  if (gate_distance_m >= 0) {
    cfg.odometry.gate_distance_m = gate_distance_m;
    cfg.odometry.gate_angle_deg = gate_angle_deg;
  }
  cfg.odometry.use_wheel_prior = use_wheel;
  slam::Slam2D slam(cfg);
  Mapped run;
  slam::test::feedLog(kShared + "/radish/aces.clf.gz", ingest, slam, [&](std::size_t n, double stamp_s) {
    run.input_stamps.push_back(stamp_s);
    return n < kScans;
  });
  slam.finish();
  run.trajectory = slam.trajectory();
  run.records = slam.scanRecords();
  run.stats = slam.stats();
  eval::Trajectory est;
  for (const auto& p : run.trajectory) est.appendPlanar(p.stamp_s, p.pose);
  eval::Trajectory gt;  // the ground-truth poses inside the fragment
  const eval::Trajectory all_gt = eval::readTum(kShared + "/radish/aces.gt.tum");
  for (const auto& p : all_gt.poses())
    if (p.stamp_s <= run.input_stamps.back() + 1e-6) gt.appendPlanar(p.stamp_s, p.planar());
  run.ate_m = eval::computeAte(est, gt, {}).translation_m.rmse;
  return run;
}

bool standing(const slam::ScanRecord& r) {
  return std::hypot(r.wheel_increment.x, r.wheel_increment.y) < 1e-3 && std::abs(r.wheel_increment.yaw) < 1e-3;
}
}  // namespace

TEST(MotionGating, StandingScansOfRealLogAreGatedAndEveryScanKeepsItsPose) {
  const Mapped off = mapFragment(0, 0);
  const Mapped on = mapFragment(-1, 0);  // shipped: 2 cm / 1 deg
  EXPECT_EQ(off.stats.scans_gated, 0u);
  // 648 of the 1500 scans have a zero wheel increment; a scan is gated only when
  // the one before it was still too (a single zero mid-turn is a missed update)
  // and within gate_max_interval_s (1 s) of the last registered scan.
  EXPECT_GT(on.stats.scans_gated, 500u);
  EXPECT_LT(on.stats.scans_gated, 700u);
  ASSERT_EQ(on.records.size(), kScans);
  std::size_t gated = 0;
  for (std::size_t i = 0; i < kScans; ++i) {
    const auto& r = on.records[i];
    if (!r.gated) continue;
    ++gated;
    EXPECT_FALSE(r.keyframe) << "gated scan " << i << " became a keyframe";
    EXPECT_FALSE(r.registered) << i;
    EXPECT_LT(std::hypot(r.wheel_increment.x, r.wheel_increment.y), 0.02) << i;
  }
  EXPECT_EQ(gated, on.stats.scans_gated);
  // A pose for every scan, stamped with the scan's own stamp.
  ASSERT_EQ(on.trajectory.size(), kScans);
  for (std::size_t i = 0; i < kScans; ++i) EXPECT_DOUBLE_EQ(on.trajectory[i].stamp_s, on.input_stamps[i]) << i;
  // A standing gated scan sits where the scan before it sits (after refinement too).
  std::size_t checked = 0;
  for (std::size_t i = 1; i < kScans; ++i) {
    if (!on.records[i].standing) continue;
    EXPECT_TRUE(standing(on.records[i])) << i;
    const common::Pose2 d = common::between(on.trajectory[i - 1].pose, on.trajectory[i].pose);
    EXPECT_LT(std::hypot(d.x, d.y), 2e-3) << i;
    EXPECT_LT(std::abs(d.yaw), 2e-3) << i;
    ++checked;
  }
  EXPECT_GT(checked, 450u);  // 539
  // Accuracy on the 67 ground-truth scans of the fragment (measured with the
  // shipped INI: ungated 0.080 m, gated 0.081 m with 569 scans gated, 539 of them
  // standing; 5 mm / 0.25 deg with a 10 s interval: 638 gated, 0.055 m).
  EXPECT_LT(off.ate_m, 0.11);
  EXPECT_LT(on.ate_m, off.ate_m + 0.02) << "off " << off.ate_m << " on " << on.ate_m;
}

TEST(MotionGating, WithoutWheelPriorNothingIsGated) {
  const Mapped r = mapFragment(-1, 0, /*use_wheel=*/false);
  EXPECT_EQ(r.stats.scans_gated, 0u);
  EXPECT_EQ(r.trajectory.size(), kScans);
}
