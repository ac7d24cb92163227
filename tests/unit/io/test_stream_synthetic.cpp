// MeasurementStream on a tiny synthetic rawlog: time order, stamp policies,
// INI overrides, late arrivals and lidar-IMU association.
#include <gtest/gtest.h>

#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CObservationIMU.h>
#include <mrpt/poses/CPose3D.h>

#include <cmath>
#include <filesystem>
#include <vector>

#include "slamnav/config/Loader.h"
#include "slamnav/io/MeasurementStream.h"
#include "slamnav/io/RawlogWriter.h"

using namespace slamnav;

namespace {
constexpr double kImuPeriodS = 0.02;

std::string writeSyntheticRawlog() {
  // One file per test: ctest runs the tests of this binary in parallel processes.
  const std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
  const std::string path = (std::filesystem::temp_directory_path() / ("slamnav_io_" + name + ".rawlog")).string();
  io::RawlogWriter w(path);
  // LASER arrives out of order (1.1 after 1.2), once with a zero stamp, once duplicated, then a gap.
  const std::vector<double> scans = {1.0, 1.2, 1.1, 0.0, 1.3, 1.3, 5.0};
  double imu_t = 0.98;
  for (double t : scans) {
    for (; imu_t <= 1.4 && imu_t <= t + 0.5; imu_t += kImuPeriodS) {
      mrpt::obs::CObservationIMU imu;
      imu.sensorLabel = "IMU";
      imu.timestamp = mrpt::Clock::fromDouble(imu_t);
      w.write(imu);
    }
    mrpt::obs::CObservation2DRangeScan scan;
    scan.sensorLabel = "LASER";
    scan.resizeScanAndAssign(5, 2.0f, true);
    scan.setScanRange(2, std::nanf(""));
    scan.timestamp = t == 0.0 ? INVALID_TIMESTAMP : mrpt::Clock::fromDouble(t);
    w.write(scan);
  }
  w.commit();
  return path;
}

io::IngestParams paramsFrom(const std::string& ini) {
  config::Loader l(config::IniFile::fromString(ini, "test.ini"));
  auto p = io::loadIngestParams(l);
  l.finish();
  return p;
}

std::vector<io::Measurement> drain(io::MeasurementStream& s) {
  std::vector<io::Measurement> out;
  while (auto m = s.next()) out.push_back(*m);
  return out;
}

std::vector<double> stampsOf(const std::vector<io::Measurement>& ms, const std::string& label) {
  std::vector<double> out;
  for (const auto& m : ms)
    if (m.label == label) out.push_back(m.stamp_s);
  return out;
}
}  // namespace

TEST(StreamSynthetic, DeliversTimeOrderedAndReportsEveryStampProblem) {
  io::MeasurementStream s(writeSyntheticRawlog(), io::IngestParams{});
  const auto ms = drain(s);
  for (std::size_t i = 1; i < ms.size(); ++i) EXPECT_GE(ms[i].stamp_s, ms[i - 1].stamp_s) << i;
  const auto laser = stampsOf(ms, "LASER");
  ASSERT_EQ(laser.size(), 5u);
  EXPECT_NEAR(laser[0], 1.0, 1e-6);
  EXPECT_NEAR(laser[1], 1.1, 1e-6);
  EXPECT_NEAR(laser[4], 5.0, 1e-6);
  const auto* st = s.report().find("LASER");
  ASSERT_NE(st, nullptr);
  EXPECT_EQ(st->kind, io::SensorKind::Scan2D);
  EXPECT_EQ(st->read, 7u);
  EXPECT_EQ(st->zero, 1u);
  EXPECT_EQ(st->non_increasing, 1u);
  EXPECT_EQ(st->gaps, 1u);
  EXPECT_EQ(st->dropped_stamp, 2u);
  EXPECT_EQ(st->invalid_values, 6u);  // one NaN per scan past the arrival checks (the duplicate included)
  EXPECT_NEAR(st->largest_gap_s, 3.7, 1e-6);
  EXPECT_TRUE(s.report().complete);
  bool zero_reported = false;
  for (const auto& i : s.report().issues)
    if (i.type == io::StampIssueType::Zero && i.label == "LASER") zero_reported = i.action == "dropped";
  EXPECT_TRUE(zero_reported);
}

TEST(StreamSynthetic, ImuBracketWithinTolerance) {
  io::MeasurementStream s(writeSyntheticRawlog(), io::IngestParams{});
  const auto first = s.next();
  ASSERT_TRUE(first);
  const io::ImuBracket b = s.imuBracket(1.1);
  ASSERT_TRUE(b.complete());
  EXPECT_LE(b.before->stamp_s, 1.1);
  EXPECT_GE(b.after->stamp_s, 1.1);
  EXPECT_LE(b.after->stamp_s - b.before->stamp_s, kImuPeriodS + 1e-6);
  EXPECT_EQ(b.before->kind, io::SensorKind::Imu);
  drain(s);
  EXPECT_FALSE(s.imuBracket(5.0).complete());
  EXPECT_EQ(s.report().imu.queries, 2u);
  EXPECT_EQ(s.report().imu.bracketed, 1u);
  EXPECT_EQ(s.report().imu.missing_before, 1u);
}

TEST(StreamSynthetic, IniOverridesPoseDisablesSensorsAndRepairs) {
  const auto p = paramsFrom(
      "[sensor.LASER]\npose_source = ini\nx_m = 0.5\nyaw_deg = 90\nstamp_policy = repair\n"
      "[sensor.IMU]\nenabled = false\n");
  io::MeasurementStream s(writeSyntheticRawlog(), p);
  const auto ms = drain(s);
  EXPECT_TRUE(stampsOf(ms, "IMU").empty());
  EXPECT_GT(s.report().find("IMU")->disabled, 0u);
  const auto laser = stampsOf(ms, "LASER");
  EXPECT_EQ(laser.size(), 7u);  // zero and duplicate repaired
  for (const auto& m : ms) {
    if (m.label != "LASER") continue;
    EXPECT_NEAR(m.T_base_sensor.translation().x(), 0.5, 1e-12);
    mrpt::poses::CPose3D pose;
    m.obs->getSensorPose(pose);
    EXPECT_NEAR(pose.x(), 0.5, 1e-9);
    EXPECT_NEAR(pose.yaw(), M_PI / 2, 1e-9);
  }
  EXPECT_EQ(s.report().find("LASER")->repaired_stamp, 2u);
}

TEST(StreamSynthetic, WithoutReorderWindowOutOfOrderScansAreLate) {
  const auto p = paramsFrom("[input]\nreorder_window_s = 0\n");
  io::MeasurementStream s(writeSyntheticRawlog(), p);
  drain(s);
  const auto* st = s.report().find("LASER");
  EXPECT_GE(st->dropped_late, 1u);
  bool late_listed = false;
  for (const auto& i : s.report().issues) late_listed |= i.type == io::StampIssueType::Late && i.label == "LASER";
  EXPECT_TRUE(late_listed);
}

TEST(StreamSynthetic, MissingFileNamesIt) {
  try {
    io::MeasurementStream s("/nonexistent/dir/log.rawlog", io::IngestParams{});
    FAIL();
  } catch (const common::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/log.rawlog"), std::string::npos);
  }
}
