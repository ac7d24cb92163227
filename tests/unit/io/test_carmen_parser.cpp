#include <gtest/gtest.h>

#include <cmath>

#include "slamnav/io/CarmenParser.h"

using namespace slamnav::io;

TEST(CarmenParser, FlaserKeepsIpcTimestampAndBothPoses) {
  const auto line = parseCarmenLine(
      "FLASER 3 1.5 2.25 81.83 0.1 0.2 0.3 1.1 1.2 1.3 976052857.337530 nohost 0.000246");
  const auto* l = std::get_if<CarmenLaser>(&line);
  ASSERT_NE(l, nullptr);
  EXPECT_EQ(l->type, "FLASER");
  ASSERT_EQ(l->ranges.size(), 3u);
  EXPECT_FLOAT_EQ(l->ranges[1], 2.25f);
  EXPECT_DOUBLE_EQ(l->laser_pose.x, 0.1);
  EXPECT_DOUBLE_EQ(l->robot_pose.x, 1.1);
  EXPECT_DOUBLE_EQ(l->robot_pose.yaw, 1.3);
  EXPECT_DOUBLE_EQ(l->stamp_s, 976052857.337530);
  EXPECT_EQ(l->host, "nohost");
  EXPECT_DOUBLE_EQ(l->logger_stamp_s, 0.000246);
  EXPECT_FALSE(l->resolution_rad.has_value());
}

TEST(CarmenParser, NanAndInfRangesParseForTheConverterToFilter) {
  const auto line = parseCarmenLine("RLASER 3 nan inf 1 0 0 0 0 0 0 12.5");
  const auto* l = std::get_if<CarmenLaser>(&line);
  ASSERT_NE(l, nullptr);
  EXPECT_TRUE(std::isnan(l->ranges[0]));
  EXPECT_TRUE(std::isinf(l->ranges[1]));
  EXPECT_DOUBLE_EQ(l->stamp_s, 12.5);
}

TEST(CarmenParser, RobotLaserCarriesItsGeometry) {
  const auto line = parseCarmenLine(
      "ROBOTLASER1 0 -1.5708 3.1416 0.0174 50.0 0.01 0 3 1 2 3 0 0.5 0.6 0.7 0.4 0.5 0.6 0.1 0.2 0.3 0.4 0.5 "
      "100.25 host 3.0");
  const auto* l = std::get_if<CarmenLaser>(&line);
  ASSERT_NE(l, nullptr);
  EXPECT_EQ(l->type, "ROBOTLASER1");
  EXPECT_DOUBLE_EQ(*l->start_angle_rad, -1.5708);
  EXPECT_DOUBLE_EQ(*l->resolution_rad, 0.0174);
  EXPECT_DOUBLE_EQ(*l->max_range_m, 50.0);
  EXPECT_EQ(l->ranges.size(), 3u);
  EXPECT_DOUBLE_EQ(l->robot_pose.x, 0.4);
  EXPECT_DOUBLE_EQ(l->stamp_s, 100.25);
}

TEST(CarmenParser, OdomParamUnknownAndComments) {
  const auto odom = parseCarmenLine("ODOM 1 2 0.5 0.3 0.1 0 976052857.337284 nohost 0.0");
  ASSERT_NE(std::get_if<CarmenOdom>(&odom), nullptr);
  EXPECT_DOUBLE_EQ(std::get<CarmenOdom>(odom).pose.y, 2.0);
  EXPECT_DOUBLE_EQ(std::get<CarmenOdom>(odom).tv_mps, 0.3);
  EXPECT_DOUBLE_EQ(std::get<CarmenOdom>(odom).stamp_s, 976052857.337284);

  const auto param = parseCarmenLine("PARAM robot_frontlaser_offset 0.25 nohost 0");
  ASSERT_NE(std::get_if<CarmenParam>(&param), nullptr);
  EXPECT_EQ(std::get<CarmenParam>(param).name, "robot_frontlaser_offset");
  EXPECT_EQ(std::get<CarmenParam>(param).value, "0.25");

  const auto unknown = parseCarmenLine("TRUEPOS 1 2 3 4 5 6 7 host 8");
  ASSERT_NE(std::get_if<CarmenUnknown>(&unknown), nullptr);
  EXPECT_EQ(std::get<CarmenUnknown>(unknown).type, "TRUEPOS");
  EXPECT_TRUE(std::holds_alternative<CarmenUnknown>(parseCarmenLine("garbage here")));
  EXPECT_TRUE(std::holds_alternative<CarmenBlank>(parseCarmenLine("# FLASER 3 a b c")));
  EXPECT_TRUE(std::holds_alternative<CarmenBlank>(parseCarmenLine("   ")));
}

TEST(CarmenParser, MalformedKnownLinesSayWhichField) {
  auto problem = [](const std::string& text) {
    try {
      parseCarmenLine(text);
    } catch (const CarmenSyntaxError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(problem("FLASER 5 1 2 3").find("range"), std::string::npos);
  EXPECT_NE(problem("FLASER 2 1 2 0 0 x 0 0 0 5").find("laser pose"), std::string::npos);
  EXPECT_NE(problem("FLASER 2 1 2 0 0 0 0 0 0").find("missing ipc_timestamp"), std::string::npos);
  EXPECT_NE(problem("FLASER -3 1 2").find("num_readings"), std::string::npos);
  EXPECT_NE(problem("ODOM 1 2").find("ODOM"), std::string::npos);
  EXPECT_NE(problem("PARAM lonely").find("PARAM"), std::string::npos);
  EXPECT_NE(problem("FLASER 2 1 2 0 0 0 0 0 0 nan").find("not finite"), std::string::npos);
}

TEST(CarmenParser, RawLaserHasGeometryButNoPoses) {
  const auto line = parseCarmenLine("RAWLASER1 0 -1.5708 3.1416 0.0174 50.0 0.01 0 3 1 2 3 0 42.5 host 1.0");
  const auto* l = std::get_if<CarmenLaser>(&line);
  ASSERT_NE(l, nullptr);
  EXPECT_EQ(l->type, "RAWLASER1");
  EXPECT_FALSE(l->has_poses);
  EXPECT_EQ(l->ranges.size(), 3u);
  EXPECT_DOUBLE_EQ(l->stamp_s, 42.5);
  EXPECT_TRUE(std::holds_alternative<CarmenUnknown>(parseCarmenLine("RAWLASER7 0 0")));
}
