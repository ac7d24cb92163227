// Global loop consistency on a real log: wrong loops injected into CARMEN
// Intel's graph between keyframes that real, verified loops already connect are
// removed by the graph check ([graph] loop_max_chi2 + the pairwise cycle test
// against their neighbours) and the map keeps the accuracy it has without them;
// with the check off they stay in and the Huber kernel alone leaves a worse map
// (on this dense graph only a little worse: 0.079 vs 0.0756 m).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "slamnav/config/Loader.h"
#include "slamnav/eval/AbsoluteTrajectoryError.h"
#include "slamnav/eval/TumFile.h"
#include "slamnav/slam/LoopConsistency.h"
#include "slamnav/slam/Slam2D.h"

#include "FeedLog.h"

namespace {
using namespace slamnav;
const std::string kShared = SLAMNAV_SHARED_DATASETS;
const std::string kIni = std::string(SLAMNAV_SOURCE_DIR) + "/ini/slam-2d.ini";

struct Mapped {
  double ate_m = 0;
  std::vector<slam::LoopRecord> injected;
  std::size_t removed = 0;
};

// Maps carmen/intel; after scan `inject_at` (and every `every` scans after it) adds the newest
// accepted loop again with its measurement displaced by `offset` — a wrong loop the verification
// would never accept.
Mapped mapWithWrongLoop(double max_chi2, std::size_t inject_at, const common::Pose2& offset, std::size_t every = 0) {
  config::Loader loader(config::IniFile::load(kIni));
  const io::IngestParams ingest = io::loadIngestParams(loader);
  slam::Slam2DConfig cfg = slam::loadSlam2DConfig(loader);
  cfg.graph.loop_max_chi2 = max_chi2;
  slam::Slam2D slam(cfg);
  std::vector<std::size_t> injected;
  slam::test::feedLog(kShared + "/carmen/intel.log.gz", ingest, slam, [&](std::size_t scans, double) {
    if (scans == inject_at || (every > 0 && scans > inject_at && (scans - inject_at) % every == 0)) {
      const auto& loops = slam.loops();
      for (std::size_t i = loops.size(); i-- > 0;)
        if (loops[i].decision.accepted) {
          const slam::LoopRecord& real = loops[i];
          injected.push_back(loops.size());
          slam.injectLoop(real.candidate, real.current, real.decision.T_cand_cur * offset, real.decision.information,
                          "injected wrong loop");
          break;
        }
    }
    return true;
  });
  slam.finish();
  Mapped out;
  EXPECT_FALSE(injected.empty()) << "no accepted loop to copy by scan " << inject_at;
  for (const std::size_t i : injected) out.injected.push_back(slam.loops().at(i));
  out.removed = slam.stats().loops_removed;
  eval::Trajectory est;
  for (const auto& p : slam.trajectory()) est.appendPlanar(p.stamp_s, p.pose);
  out.ate_m = eval::computeAte(est, eval::readTum(kShared + "/carmen/intel.gt.tum"), {}).translation_m.rmse;
  return out;
}
}  // namespace

TEST(LoopConsistency, WrongLoopsInRealGraphAreRemovedAndMapStaysWithinBound) {
  // 13 wrong loops (scans 300, 350, ..., 900), each a real verified loop displaced by 1 m / 5 deg.
  const common::Pose2 wrong(1.0, 0.0, 5.0 * M_PI / 180.0);
  const Mapped on = mapWithWrongLoop(10.0, 300, wrong, 50);
  ASSERT_EQ(on.injected.size(), 13u);
  for (const auto& w : on.injected) {
    EXPECT_FALSE(w.decision.accepted) << w.candidate << " -> " << w.current << ": " << w.decision.reason;
    EXPECT_NE(w.decision.reason.find("inconsistent with the graph"), std::string::npos) << w.decision.reason;
    EXPECT_EQ(w.final_weight, -1.0);  // not in the final graph
  }
  EXPECT_LT(on.ate_m, 0.08);  // 0.0755 without any wrong loop
  // Check off: the same loops stay in; the Huber kernel alone limits but does not undo their pull.
  const Mapped off = mapWithWrongLoop(0.0, 300, wrong, 50);
  for (const auto& w : off.injected) EXPECT_TRUE(w.decision.accepted);
  EXPECT_GT(off.ate_m, on.ate_m + 0.001);
  std::printf("13 wrong loops: check on: ATE %.4f m, %zu removed; check off: ATE %.4f m\n", on.ate_m, on.removed,
              off.ate_m);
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
