// MeasurementStream on small inline CARMEN logs: conversion to MRPT scans and
// odometry, PARAM handling, unknown and malformed lines.
#include <gtest/gtest.h>

#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CObservationIMU.h>

#include <filesystem>
#include <fstream>

#include "slamnav/config/Loader.h"
#include "slamnav/io/MeasurementStream.h"

using namespace slamnav;

namespace {
std::string writeText(const std::string& name, const std::string& text) {
  const std::string path = (std::filesystem::temp_directory_path() / name).string();
  std::ofstream(path) << text;
  return path;
}

const char* kLog =
    "# CARMEN log\n"
    "PARAM robot_frontlaser_offset 0.2 nohost 0\n"
    "ODOM 0 0 0 0 0 0 10.0 nohost 0\n"
    "FLASER 4 1 2 nan 90 0.2 0 0 0 0 0 10.05 nohost 0.05\n"
    "SYNC tag\n"
    "ODOM 0.1 0 0 0.5 0 0 10.1 nohost 0.1\n"
    "FLASER 4 1 2 3 4 0.3 0 0 0.1 0 0 10.15 nohost 0.15\n";

io::IngestParams skipMalformed() {
  config::Loader l(config::IniFile::fromString("[carmen]\nmalformed_lines = skip\n", "t.ini"));
  return io::loadIngestParams(l);
}
}  // namespace

TEST(CarmenStream, ScansOdometryAndParams) {
  io::MeasurementStream s(writeText("slamnav_io_a.log", kLog), io::IngestParams{});
  std::vector<io::Measurement> scans, odom;
  while (auto m = s.next()) (m->kind == io::SensorKind::Scan2D ? scans : odom).push_back(*m);
  ASSERT_EQ(scans.size(), 2u);
  ASSERT_EQ(odom.size(), 2u);
  EXPECT_DOUBLE_EQ(scans[0].stamp_s, 10.05);
  EXPECT_EQ(scans[0].record, 4u);  // line number
  EXPECT_NEAR(scans[1].odometry->x, 0.1, 1e-12);
  EXPECT_NEAR(scans[0].T_base_sensor.translation().x(), 0.2, 1e-12);
  const auto& scan = dynamic_cast<const mrpt::obs::CObservation2DRangeScan&>(*scans[0].obs);
  EXPECT_EQ(scan.getScanSize(), 4u);
  EXPECT_TRUE(scan.getScanRangeValidity(0));
  EXPECT_FALSE(scan.getScanRangeValidity(2));  // NaN
  EXPECT_FALSE(scan.getScanRangeValidity(3));  // beyond the 80 m max range
  EXPECT_EQ(s.report().find("FLASER")->invalid_values, 1u);
  EXPECT_EQ(s.report().unknown_lines.at("SYNC"), 1u);
  EXPECT_DOUBLE_EQ(odom[1].stamp_s, 10.1);
  EXPECT_EQ(s.report().format, "carmen");
}

TEST(CarmenStream, MalformedLineFailsWithFileAndLineAfterDeliveringWhatCameBefore) {
  const std::string path = writeText("slamnav_io_b.log", std::string(kLog) + "FLASER 4 1 2\n" + kLog);
  io::MeasurementStream s(path, io::IngestParams{});
  std::size_t delivered = 0;
  try {
    while (s.next()) ++delivered;
    FAIL() << "no error";
  } catch (const common::TruncatedInputError&) {
    FAIL() << "not a truncation";
  } catch (const common::InputError& e) {
    EXPECT_EQ(e.record(), 8u);
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("malformed_lines = skip"), std::string::npos);
  }
  EXPECT_EQ(delivered, 4u);
  EXPECT_FALSE(s.report().complete);
}

TEST(CarmenStream, MalformedLinesCanBeSkippedAndCounted) {
  io::MeasurementStream s(writeText("slamnav_io_c.log", std::string(kLog) + "ODOM 1 x\n"), skipMalformed());
  std::size_t delivered = 0;
  while (s.next()) ++delivered;
  EXPECT_EQ(delivered, 4u);
  EXPECT_EQ(s.report().malformed_lines_skipped, 1u);
  EXPECT_EQ(s.report().malformed_line_numbers.at(0), 8u);
  EXPECT_TRUE(s.report().complete);
}

TEST(CarmenStream, CutLastLineIsATruncation) {
  io::MeasurementStream s(writeText("slamnav_io_d.log", std::string(kLog) + "FLASER 4 1 2"), io::IngestParams{});
  std::size_t delivered = 0;
  EXPECT_THROW(
      {
        while (s.next()) ++delivered;
      },
      common::TruncatedInputError);
  EXPECT_EQ(delivered, 4u);
}

TEST(CarmenStream, ImuLinesBecomeImuMeasurementsForTheAssociation) {
  std::string text = "FLASER 4 1 2 3 4 0 0 0 0 0 0 10.05 nohost 0\n";
  for (int i = 0; i < 10; ++i)
    text += "IMU 0.1 0.2 9.8 1 0 0 0 0.3 0.1 0.5 0.01 0.02 0.03 " + std::to_string(10.0 + 0.02 * i) + " host 0\n";
  io::MeasurementStream s(writeText("slamnav_io_imu.log", text), io::IngestParams{});
  const auto first = s.next();
  ASSERT_TRUE(first);
  const auto b = s.imuBracket(10.05);
  ASSERT_TRUE(b.complete());
  EXPECT_NEAR(b.before->stamp_s, 10.04, 1e-9);
  EXPECT_NEAR(b.after->stamp_s, 10.06, 1e-9);
  const auto& imu = dynamic_cast<const mrpt::obs::CObservationIMU&>(*b.after->obs);
  EXPECT_DOUBLE_EQ(imu.get(mrpt::obs::IMU_Z_ACC), 9.8);
  EXPECT_DOUBLE_EQ(imu.get(mrpt::obs::IMU_WZ), 0.03);
  EXPECT_DOUBLE_EQ(imu.get(mrpt::obs::IMU_ORI_QUAT_W), 1.0);
  EXPECT_EQ(b.after->kind, io::SensorKind::Imu);
}
