// Matchers on real consecutive scans: SENA (MRPT rawlog, through ScanConversion)
// and the Intel lab (CARMEN), against ground truth where the log has it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <mrpt/io/CFileGZInputStream.h>
#include <mrpt/obs/CActionRobotMovement2D.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CRawlog.h>
#include <mrpt/serialization/CArchive.h>

#include "CarmenLog.h"
#include "slamnav/odometry/ScanConversion.h"
#include "slamnav/odometry/ScanMatcher.h"
#include "slamnav/odometry/ScanPreprocessor.h"

using namespace slamnav;
using namespace slamnav::odometry;

namespace {
const char* kMethods[] = {"icp_point_to_point", "icp_point_to_line", "ndt", "hybrid"};

struct Frame {
  Points2 points;
  common::Pose2 T_odom_base;
};

std::vector<Frame> senaFrames(std::size_t max_frames) {
  mrpt::io::CFileGZInputStream in(std::string(SLAMNAV_MRPT_DATASETS) +
                                  "/2006-01ENE-21-SENA_Telecom Faculty_one_loop_only.rawlog");
  auto arch = mrpt::serialization::archiveFrom(in);
  mrpt::obs::CActionCollection::Ptr actions;
  mrpt::obs::CSensoryFrame::Ptr sf;
  mrpt::obs::CObservation::Ptr obs;
  std::size_t entry = 0;
  std::vector<Frame> out;
  common::Pose2 T_odom_base;
  PreprocessParams pre;
  while (out.size() < max_frames &&
         mrpt::obs::CRawlog::getActionObservationPairOrObservation(arch, actions, sf, obs, entry)) {
    if (!actions || !sf) continue;
    if (auto mv = actions->getBestMovementEstimation()) {
      const auto d = mv->poseChange->getMeanVal();
      T_odom_base = T_odom_base * common::Pose2(d.x(), d.y(), d.phi());
    }
    if (auto scan = sf->getObservationByClass<mrpt::obs::CObservation2DRangeScan>())
      out.push_back({preprocessScan(toPolarScan(*scan), pre), T_odom_base});
  }
  return out;
}

MatcherParams params(const std::string& method) {
  MatcherParams p;
  p.method = method;
  p.ndt_cell_m = 0.5;
  return p;
}
}  // namespace

TEST(RealScans, SenaConversionGivesPlausibleScans) {
  const auto frames = senaFrames(5);
  ASSERT_EQ(frames.size(), 5u);
  for (const auto& f : frames) {
    EXPECT_GT(f.points.size(), 50u);
    for (const auto& p : f.points) EXPECT_LT(p.norm(), 30.0);
  }
}

// Every matcher registers consecutive SENA scans from the odometry guess, and
// NDT and ICP agree with each other.
TEST(RealScans, SenaMatchersAgree) {
  const auto frames = senaFrames(40);
  ASSERT_GE(frames.size(), 30u);
  int compared = 0, agree = 0;
  for (std::size_t i = 0; i + 1 < frames.size(); ++i) {
    const MatchTarget target(frames[i].points);
    const common::Pose2 guess = common::between(frames[i].T_odom_base, frames[i + 1].T_odom_base);
    std::vector<MatchResult> r;
    for (const char* m : kMethods) r.push_back(makeScanMatcher(params(m))->match(frames[i + 1].points, target, guess));
    const MatchResult& ref = r[1];  // point-to-line
    if (!ref.success()) continue;
    ++compared;
    bool all = true;
    for (const auto& x : r) {
      const common::Pose2 d = common::between(ref.T_target_source, x.T_target_source);
      all = all && x.success() && std::hypot(d.x, d.y) < 0.05 && std::abs(d.yaw) < 1.0 * M_PI / 180;
    }
    agree += all;
  }
  EXPECT_GE(compared, 35);
  EXPECT_GE(agree, compared * 9 / 10) << agree << " of " << compared;
}

// Intel lab, CARMEN scans about 1 m / 10 deg apart with noisy odometry: every
// matcher's relative pose against the ground-truth relative pose.
TEST(RealScans, IntelConsecutiveScansMatchGroundTruth) {
  const std::string dir = std::string(SLAMNAV_SHARED_DATASETS) + "/carmen/";
  const auto scans = test::readFlaser(dir + "intel.log.gz", 80);
  const auto gt = test::readTum(dir + "intel.gt.tum");
  PreprocessParams pre;
  for (const char* m : kMethods) {
    std::vector<double> et, er;
    int failed = 0;
    const auto matcher = makeScanMatcher(params(m));
    for (std::size_t i = 0; i + 1 < scans.size(); ++i) {
      const auto ga = gt.find(scans[i].stamp_s), gb = gt.find(scans[i + 1].stamp_s);
      ASSERT_TRUE(ga != gt.end() && gb != gt.end());
      const MatchTarget target(preprocessScan(test::toPolar(scans[i]), pre));
      const common::Pose2 guess = common::between(scans[i].T_odom_base, scans[i + 1].T_odom_base);
      const MatchResult r = matcher->match(preprocessScan(test::toPolar(scans[i + 1]), pre), target, guess);
      if (!r.success()) {
        ++failed;
        continue;
      }
      const common::Pose2 e = common::between(common::between(ga->second, gb->second), r.T_target_source);
      et.push_back(std::hypot(e.x, e.y));
      er.push_back(std::abs(e.yaw));
    }
    ASSERT_FALSE(et.empty()) << m;
    std::sort(et.begin(), et.end());
    std::sort(er.begin(), er.end());
    std::cout << m << ": failed " << failed << " median " << et[et.size() / 2] << " m "
              << er[er.size() / 2] * 180 / M_PI << " deg, p90 " << et[et.size() * 9 / 10] << " m\n";
    EXPECT_LE(failed, 8) << m;
    EXPECT_LT(et[et.size() / 2], 0.04) << m;  // the ground truth itself is good to ~3 cm
    EXPECT_LT(er[er.size() / 2], 0.5 * M_PI / 180) << m;
    EXPECT_LT(et[et.size() * 9 / 10], 0.10) << m;
  }
}
