// Real data: MRPT's own VLP-16 recording decodes with the same decoder our
// packets go through (16 rings, sane ranges, per-point stamps within a sweep).
#include <gtest/gtest.h>

#include <mrpt/io/CFileGZInputStream.h>
#include <mrpt/obs/CObservationVelodyneScan.h>
#include <mrpt/obs/CRawlog.h>
#include <mrpt/serialization/CArchive.h>

#include <cmath>
#include <set>

using mrpt::obs::CObservationVelodyneScan;

TEST(MrptVlp16, TheRealRecordingDecodes) {
  mrpt::obs::CRawlog log;
  ASSERT_TRUE(log.loadFromRawLogFile(std::string(SLAMNAV_MRPT_DATASETS) + "/test_velodyne_VLP16.rawlog"));
  int scans = 0;
  for (std::size_t i = 0; i < log.size(); ++i) {
    auto obs = std::dynamic_pointer_cast<CObservationVelodyneScan>(log.getAsObservation(i));
    if (!obs) continue;
    ++scans;
    CObservationVelodyneScan::TGeneratePointCloudParameters p;
    p.generatePerPointTimestamp = true;
    obs->generatePointCloud(p);
    const auto& pc = obs->point_cloud;
    ASSERT_GT(pc.size(), 1000u);
    std::set<int> rings(pc.laser_id.begin(), pc.laser_id.end());
    EXPECT_EQ(rings.size(), 16u);
    double max_r = 0, min_r = 1e9;
    for (std::size_t k = 0; k < pc.size(); ++k) {
      const double r = std::sqrt(pc.x[k] * pc.x[k] + pc.y[k] * pc.y[k] + pc.z[k] * pc.z[k]);
      max_r = std::max(max_r, r), min_r = std::min(min_r, r);
    }
    EXPECT_GE(min_r, 0.99);   // decoder's default minimum distance
    EXPECT_LE(max_r, 130.0);  // 16-bit 2 mm units
    ASSERT_EQ(pc.timestamp.size(), pc.size());
    const auto [lo, hi] = std::minmax_element(pc.timestamp.begin(), pc.timestamp.end());
    EXPECT_LT(mrpt::system::timeDifference(*lo, *hi), 0.2);  // one sweep (or a fragment of one)
    EXPECT_EQ(obs->scan_packets[0].velodyne_model_ID, 0x22);
  }
  EXPECT_GE(scans, 1);
}
