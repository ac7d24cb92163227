// The whole CARMEN Seattle log (241 real scans 2 s apart, simulated odometry)
// through the 2D pipeline with the shipped ini/slam-2d.ini, against its ground
// truth. Its junction (scan 64) and corners (84, ...) are where the odometry's
// wide adaptive pairing used to turn the far square by 1.5-2.5 deg (ATE 0.119 m);
// the coarse-to-fine pairing ([matcher] fine_correspondence_m) keeps the heading.
#include <gtest/gtest.h>

#include <cstdio>

#include "slamnav/config/Loader.h"
#include "slamnav/eval/AbsoluteTrajectoryError.h"
#include "slamnav/eval/TumFile.h"
#include "slamnav/slam/Slam2D.h"

#include "FeedLog.h"

namespace {
using namespace slamnav;
const std::string kShared = SLAMNAV_SHARED_DATASETS;
const std::string kIni = std::string(SLAMNAV_SOURCE_DIR) + "/ini/slam-2d.ini";

// ATE (m) of the mapped Seattle trajectory; `fine_m` < 0 keeps the shipped value.
double mapSeattle(double fine_m) {
  config::Loader loader(config::IniFile::load(kIni));
  const io::IngestParams ingest = io::loadIngestParams(loader);
  slam::Slam2DConfig cfg = slam::loadSlam2DConfig(loader);
  if (fine_m >= 0) cfg.matcher.fine_correspondence_m = fine_m;
  slam::Slam2D slam(cfg);
  slam::test::feedLog(kShared + "/carmen/seattle.log.gz", ingest, slam);
  slam.finish();
  eval::Trajectory est;
  for (const auto& p : slam.trajectory()) est.appendPlanar(p.stamp_s, p.pose);
  return eval::computeAte(est, eval::readTum(kShared + "/carmen/seattle.gt.tum"), {}).translation_m.rmse;
}
}  // namespace

TEST(SeattleAccuracy, ShippedConfigWithinTenCentimetresAndFineStageIsWhy) {
  const double shipped = mapSeattle(-1.0);
  EXPECT_LT(shipped, 0.06);  // measured 0.036-0.038 m
  const double without = mapSeattle(0.0);
  EXPECT_GT(without, 0.10);  // measured 0.119-0.129 m
  std::printf("seattle ATE: shipped %.4f m, without the fine stage %.4f m\n", shipped, without);
}
