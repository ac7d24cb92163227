#include <gtest/gtest.h>

#include "slamnav/config/Loader.h"
#include "slamnav/io/IngestParams.h"

using namespace slamnav;

namespace {
std::string errorOf(const std::string& text) {
  try {
    config::Loader l(config::IniFile::fromString(text, "t.ini"));
    io::loadIngestParams(l);
    l.finish();
  } catch (const common::ConfigError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(IngestParams, ShippedIniLoadsStrictlyAndMatchesTheDefaults) {
  config::Loader l(config::IniFile::load(std::string(SLAMNAV_SOURCE_DIR) + "/ini/ingest.ini"));
  const io::IngestParams p = io::loadIngestParams(l);
  l.finish();
  const io::IngestParams d;
  EXPECT_EQ(p.input.reorder_window_s, d.input.reorder_window_s);
  EXPECT_EQ(p.input.stamp_policy, d.input.stamp_policy);
  EXPECT_EQ(p.input.imu_tolerance_s, d.input.imu_tolerance_s);
  EXPECT_EQ(p.carmen.start_angle_deg, d.carmen.start_angle_deg);
  EXPECT_EQ(p.carmen.malformed_lines, d.carmen.malformed_lines);
  EXPECT_TRUE(p.sensors.empty());
}

TEST(IngestParams, SensorSectionsInheritInputDefaults) {
  config::Loader l(config::IniFile::fromString(
      "[input]\nstamp_policy = repair\nmax_gap_s = 2\n[sensor.LASER]\npose_source = ini\nx_m = 0.3\n", "t.ini"));
  const io::IngestParams p = io::loadIngestParams(l);
  l.finish();
  const io::SensorParams laser = p.forLabel("LASER");
  EXPECT_EQ(laser.pose_source, "ini");
  EXPECT_DOUBLE_EQ(laser.x_m, 0.3);
  EXPECT_EQ(laser.stamp_policy, "repair");
  EXPECT_DOUBLE_EQ(laser.max_gap_s, 2.0);
  EXPECT_EQ(p.forLabel("IMU").stamp_policy, "repair");
  EXPECT_EQ(l.effective().value("sensor.LASER", "stamp_policy").value_or(""), "repair");
}

TEST(IngestParams, BadKeysAndValuesAreConfigErrors) {
  EXPECT_NE(errorOf("[input]\nreorder_window = 1\n").find("did you mean 'reorder_window_s'"), std::string::npos);
  EXPECT_NE(errorOf("[sensor.LASER]\nstamp_policy = fix\n").find("[sensor.LASER] stamp_policy"), std::string::npos);
  EXPECT_NE(errorOf("[carmen]\nmalformed_lines = ignore\n").find("malformed_lines"), std::string::npos);
  EXPECT_NE(errorOf("[carmen]\nmin_range_m = 5\nmax_range_m = 2\n").find("min_range_m"), std::string::npos);
  EXPECT_NE(errorOf("[sensors.LASER]\n").find("unknown section"), std::string::npos);
}
