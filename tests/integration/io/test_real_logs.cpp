// MeasurementStream on the real logs: MRPT's datasets and the Freiburg/Radish
// CARMEN logs, against facts known about them.
#include <gtest/gtest.h>

#include <mrpt/obs/CObservation2DRangeScan.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "slamnav/common/Error.h"
#include "slamnav/io/CloudPoints.h"
#include "slamnav/io/MeasurementStream.h"

using namespace slamnav;

namespace {
const std::string kMrpt = SLAMNAV_MRPT_DATASETS;
const std::string kShared = SLAMNAV_SHARED_DATASETS;
constexpr double kDeg = M_PI / 180.0;

struct Collected {
  std::vector<io::Measurement> scans, odometry, clouds;
};

Collected collect(io::MeasurementStream& s) {
  Collected c;
  while (auto m = s.next()) {
    if (m->kind == io::SensorKind::Scan2D) c.scans.push_back(*m);
    if (m->kind == io::SensorKind::WheelOdometry) c.odometry.push_back(*m);
    if (m->kind == io::SensorKind::Cloud3D) c.clouds.push_back(*m);
  }
  return c;
}

void expectStrictlyIncreasing(const std::vector<io::Measurement>& ms) {
  for (std::size_t i = 1; i < ms.size(); ++i) ASSERT_GT(ms[i].stamp_s, ms[i - 1].stamp_s) << "at " << i;
}
}  // namespace

TEST(RealLogs, SenaRawlogHasItsScansAndOdometryActions) {
  io::MeasurementStream s(kMrpt + "/2006-01ENE-21-SENA_Telecom Faculty_one_loop_only.rawlog", io::IngestParams{});
  const Collected c = collect(s);
  // 449 objects: a sensory frame, then 224 (action, frame) pairs. MRPT's pair
  // reader (rawlog-edit --info) skips the leading frame and counts 224 scans.
  EXPECT_EQ(c.scans.size(), 225u);
  EXPECT_EQ(c.odometry.size(), 224u);
  EXPECT_EQ(s.report().format, "rawlog (actions/sensory frames)");
  expectStrictlyIncreasing(c.scans);
  expectStrictlyIncreasing(c.odometry);
  // Accumulated odometry: the robot drives a loop of tens of metres.
  double path = 0;
  for (std::size_t i = 1; i < c.odometry.size(); ++i)
    path += std::hypot(c.odometry[i].odometry->x - c.odometry[i - 1].odometry->x,
                       c.odometry[i].odometry->y - c.odometry[i - 1].odometry->y);
  EXPECT_GT(path, 20.0);
  EXPECT_NEAR(c.scans[0].T_base_sensor.translation().x(), 0.78, 1e-3);  // the rawlog's sensor pose
  EXPECT_TRUE(s.report().complete);
}

TEST(RealLogs, IntelClfHasEveryScanTimeOrderedWithCarmenGeometry) {
  io::MeasurementStream s(kShared + "/radish/intel.clf.gz", io::IngestParams{});
  const Collected c = collect(s);
  ASSERT_EQ(c.scans.size(), 13631u);
  EXPECT_EQ(c.odometry.size(), 26915u);
  expectStrictlyIncreasing(c.scans);
  const auto* st = s.report().find("FLASER");
  ASSERT_NE(st, nullptr);
  EXPECT_NEAR(st->fov_deg, 180.0, 1e-4);  // MRPT stores the aperture as float
  EXPECT_NEAR(st->aperture_deg, 179.0, 1e-4);
  EXPECT_EQ(st->min_points, 180u);
  EXPECT_EQ(st->max_points, 180u);
  EXPECT_EQ(st->dropped_late + st->dropped_stamp, 0u);
  // Ray directions in the base frame: -90 .. +89 degrees, counter-clockwise.
  const auto& scan = dynamic_cast<const mrpt::obs::CObservation2DRangeScan&>(*c.scans[0].obs);
  EXPECT_TRUE(scan.rightToLeft);
  EXPECT_NEAR(scan.getScanAngle(0) + scan.sensorPose.yaw(), -90.0 * kDeg, 1e-5);
  EXPECT_NEAR(scan.getScanAngle(179) + scan.sensorPose.yaw(), 89.0 * kDeg, 1e-5);
  for (const auto& m : c.scans) ASSERT_TRUE(m.odometry.has_value());
  // Every ground-truth stamp (the ipc_timestamp) names one of our scans.
  std::set<long long> ours;
  for (const auto& m : c.scans) ours.insert(std::llround(m.stamp_s * 1e6));
  std::ifstream gt(kShared + "/radish/intel.gt.tum");
  std::size_t matched = 0, total = 0;
  for (std::string line; std::getline(gt, line);) {
    if (line.empty() || line[0] == '#') continue;
    ++total;
    matched += ours.count(std::llround(std::stod(line) * 1e6));
  }
  EXPECT_EQ(total, 910u);
  EXPECT_EQ(matched, total);
}

TEST(RealLogs, CarmenLogsWith360And361BeamsCover180Degrees) {
  for (const char* name : {"freiburg-101", "seattle"}) {
    io::MeasurementStream s(kShared + "/carmen/" + name + ".log.gz", io::IngestParams{});
    const Collected c = collect(s);
    EXPECT_GT(c.scans.size(), 200u) << name;
    const auto* st = s.report().find("FLASER");
    EXPECT_NEAR(st->resolution_deg, 0.5, 1e-6) << name;
    EXPECT_NEAR(st->aperture_deg, st->max_points == 361 ? 180.0 : 179.5, 1e-4) << name;
  }
}

TEST(RealLogs, VelodyneAndRgbdCloudsDecode) {
  for (const char* name : {"test_velodyne_VLP16.rawlog", "tests_rgbd.rawlog"}) {
    io::MeasurementStream s(kMrpt + "/" + name, io::IngestParams{});
    const Collected c = collect(s);
    ASSERT_EQ(c.clouds.size(), 1u) << name;
    const Eigen::Matrix3Xf P = io::cloudPointsInSensorFrame(c.clouds[0]);
    EXPECT_GT(P.cols(), 1000) << name;
    EXPECT_TRUE(P.allFinite()) << name;
    EXPECT_GT(P.colwise().norm().maxCoeff(), 1.0f) << name;  // metres, not raw units
    EXPECT_GT(s.report().find(c.clouds[0].label)->max_points, 1000u) << name;
  }
}

TEST(RealLogs, GnssAndOtherClassesAreTypedAndCounted) {
  io::MeasurementStream s(kMrpt + "/test_rtk_path.rawlog", io::IngestParams{});
  std::size_t gnss = 0, other = 0;
  while (auto m = s.next()) (m->kind == io::SensorKind::Gnss ? gnss : other) += 1;
  EXPECT_EQ(gnss, 691u);
  EXPECT_EQ(s.report().other_classes.at("mrpt::obs::CObservationComment"), 1u);
  EXPECT_EQ(s.report().find("GPS_RTK_REAR")->delivered, 77u);
}

TEST(RealLogs, FormatComesFromTheContentNotTheName) {
  const std::string misnamed = (std::filesystem::temp_directory_path() / "slamnav_io_misnamed.clf").string();
  std::filesystem::copy_file(kMrpt + "/localization_demo.rawlog", misnamed,
                             std::filesystem::copy_options::overwrite_existing);
  io::MeasurementStream s(misnamed, io::IngestParams{});
  const Collected c = collect(s);
  EXPECT_EQ(c.scans.size(), 37u);
  EXPECT_EQ(s.report().format, "rawlog (actions/sensory frames)");
}

TEST(RealLogs, DirectoryIsATypedError) {
  const auto dir = std::filesystem::temp_directory_path();
  try {
    io::MeasurementStream s(dir.string(), io::IngestParams{});
    FAIL();
  } catch (const common::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("directory"), std::string::npos) << e.what();
  }
}
