// Global loop consistency on a real log: a wrong loop injected into CARMEN
// Intel's graph between keyframes that real, verified loops already connect is
// removed by the graph check ([graph] loop_max_chi2 + the pairwise cycle test of
// its neighbours), and the map stays within its ground-truth bound; with the
// check off, the same loop stays in and the map is measurably worse.
#include <gtest/gtest.h>

#include <mrpt/obs/CObservation2DRangeScan.h>

#include <cmath>

#include "slamnav/config/Loader.h"
#include "slamnav/eval/AbsoluteTrajectoryError.h"
#include "slamnav/eval/TumFile.h"
#include "slamnav/io/MeasurementStream.h"
#include "slamnav/odometry/ScanConversion.h"
#include "slamnav/slam/LoopConsistency.h"
#include "slamnav/slam/Slam2D.h"
#include "slamnav/slam/WheelOdometryTracker.h"

namespace {
using namespace slamnav;
const std::string kShared = SLAMNAV_SHARED_DATASETS;
const std::string kIni = std::string(SLAMNAV_SOURCE_DIR) + "/ini/slam-2d.ini";

struct Mapped {
  double ate_m = 0;
  slam::LoopRecord injected;
  std::size_t removed = 0;
};

// Maps carmen/intel; after scan `inject_at` adds the newest accepted loop again with its
// measurement displaced by (dx, dy, dyaw) — a wrong loop the verification would never accept.
Mapped mapWithWrongLoop(double max_chi2, std::size_t inject_at, const common::Pose2& offset) {
  config::Loader loader(config::IniFile::load(kIni));
  const io::IngestParams ingest = io::loadIngestParams(loader);
  slam::Slam2DConfig cfg = slam::loadSlam2DConfig(loader);
  cfg.graph.loop_max_chi2 = max_chi2;
  slam::Slam2D slam(cfg);
  slam::WheelOdometryTracker wheel;
  io::MeasurementStream stream(kShared + "/carmen/intel.log.gz", ingest);
  std::size_t scans = 0, injected = static_cast<std::size_t>(-1);
  while (auto m = stream.next()) {
    if (m->kind == io::SensorKind::WheelOdometry && m->odometry) wheel.addOdometry(m->stamp_s, *m->odometry);
    if (m->kind != io::SensorKind::Scan2D) continue;
    auto obs = std::dynamic_pointer_cast<mrpt::obs::CObservation2DRangeScan>(m->obs);
    if (!obs) continue;
    odometry::PolarScan polar = odometry::toPolarScan(*obs);
    polar.stamp_s = m->stamp_s;
    slam.addScan(polar, wheel.atScan(m->stamp_s, m->odometry));
    if (++scans == inject_at) {
      const auto& loops = slam.loops();
      for (std::size_t i = loops.size(); i-- > 0;)
        if (loops[i].decision.accepted) {
          const slam::LoopRecord& real = loops[i];
          injected = loops.size();
          slam.injectLoop(real.candidate, real.current, real.decision.T_cand_cur * offset, real.decision.information,
                          "injected wrong loop");
          break;
        }
    }
  }
  slam.finish();
  Mapped out;
  EXPECT_NE(injected, static_cast<std::size_t>(-1)) << "no accepted loop to copy by scan " << inject_at;
  if (injected < slam.loops().size()) out.injected = slam.loops()[injected];
  out.removed = slam.stats().loops_removed;
  eval::Trajectory est;
  for (const auto& p : slam.trajectory()) est.appendPlanar(p.stamp_s, p.pose);
  out.ate_m = eval::computeAte(est, eval::readTum(kShared + "/carmen/intel.gt.tum"), {}).translation_m.rmse;
  return out;
}
}  // namespace

TEST(LoopConsistency, WrongLoopInRealGraphIsRemovedAndMapStaysWithinBound) {
  const common::Pose2 wrong(2.0, 0.0, 10.0 * M_PI / 180.0);  // 2 m / 10 deg off the real relative pose
  const Mapped on = mapWithWrongLoop(10.0, 600, wrong);
  EXPECT_FALSE(on.injected.decision.accepted) << on.injected.decision.reason;
  EXPECT_NE(on.injected.decision.reason.find("inconsistent with the graph"), std::string::npos)
      << on.injected.decision.reason;
  EXPECT_EQ(on.injected.final_weight, -1.0);  // not in the final graph
  EXPECT_LT(on.ate_m, 0.10);                  // 0.076 without the wrong loop
  const Mapped off = mapWithWrongLoop(0.0, 600, wrong);
  EXPECT_TRUE(off.injected.decision.accepted);
  EXPECT_GT(off.ate_m, on.ate_m);  // the kernel alone lets the wrong loop bend the map
}

TEST(LoopConsistency, PairwiseCycleAgreesForConsistentLoopsAndNotForDisplacedOne) {
  // Keyframes on a straight line, 1 m apart; loops 10 -> 0 and 11 -> 1 (same geometry) agree.
  std::vector<common::Pose2> T;
  for (int k = 0; k < 12; ++k) T.emplace_back(k * 1.0, 0.0, 0.0);
  const Eigen::Matrix3d info = Eigen::Vector3d(100.0, 100.0, 1000.0).asDiagonal();  // 10 cm, 1.8 deg
  const slam::LoopEdge2 a{0, 10, common::between(T[0], T[10]), info};
  const slam::LoopEdge2 b{1, 11, common::between(T[1], T[11]), info};
  EXPECT_LT(slam::pairwiseCycleChi2(a, b, T), 1e-9);
  slam::LoopEdge2 c = b;
  c.T_from_to = c.T_from_to * common::Pose2(0.5, 0.0, 0.0);  // 0.5 m = 5 sigma
  EXPECT_GT(slam::pairwiseCycleChi2(a, c, T), 10.0);
  const slam::LoopSupport s = slam::loopSupport(c, {a, b, c}, T, 3, 10.0);
  EXPECT_EQ(s.consistent, 0);
  EXPECT_EQ(s.inconsistent, 2);
  EXPECT_TRUE(slam::graphRejects(s));
  EXPECT_FALSE(slam::graphRejects(slam::loopSupport(c, {c}, T, 3, 10.0)));  // nobody to check it
}
