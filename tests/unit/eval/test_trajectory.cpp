#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include "slamnav/common/Error.h"
#include "slamnav/eval/PlanarTextFile.h"
#include "slamnav/eval/TumFile.h"

using namespace slamnav;
using common::Pose2;

namespace {
std::string errorOf(const std::string& text) {
  try {
    eval::parseTum(text, "x.tum");
  } catch (const common::InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(Tum, RoundTripKeepsMicrosecondStampsAndPoses) {
  eval::Trajectory t;
  t.appendPlanar(1234567.123456, Pose2(1.5, -2.25, 3.0));
  t.appendPlanar(1234567.123457, Pose2(-7.0, 0.125, -3.1));
  const auto path = (std::filesystem::temp_directory_path() / "slamnav_eval_roundtrip.tum").string();
  eval::writeTum(path, t);
  const auto back = eval::readTum(path);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_NEAR(back[0].stamp_s, 1234567.123456, 1e-7);
  EXPECT_NEAR(back[1].stamp_s, 1234567.123457, 1e-7);
  EXPECT_NEAR(back[1].planar().x, -7.0, 1e-9);
  EXPECT_NEAR(back[1].planar().yaw, -3.1, 1e-8);
  EXPECT_NEAR(back[0].planar().yaw, 3.0, 1e-8);
  std::filesystem::remove(path);
}

TEST(Tum, ErrorsNameFileAndLine) {
  EXPECT_NE(errorOf("# c\n1 0 0 0 0 0 0 1\n2 0 0 0 0 0 1\n").find("x.tum: line 3: expected 8 numbers"),
            std::string::npos);
  EXPECT_NE(errorOf("1 0 0 0 0 0 0 1\n2 0 zero 0 0 0 0 1\n").find("line 2: 'zero' is not a finite number"),
            std::string::npos);
  EXPECT_NE(errorOf("1 0 0 0 0 0 0 1\n1 0 0 0 0 0 0 1\n").find("line 2: stamp"), std::string::npos);
  EXPECT_NE(errorOf("1 0 0 0 0 0 0 2\n").find("line 1: quaternion norm"), std::string::npos);
  EXPECT_NE(errorOf("1 0 0 0 0 0 0 nan\n").find("not a finite number"), std::string::npos);
  try {
    eval::readTum("/nonexistent/dir/a.tum");
    FAIL();
  } catch (const common::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/a.tum"), std::string::npos);
  }
}

TEST(Trajectory, LooksUpExactNearestAndInterpolated) {
  eval::Trajectory t;
  t.appendPlanar(10.0, Pose2(0, 0, 3.0));
  t.appendPlanar(11.0, Pose2(2, 0, -3.0));  // shortest arc crosses +-pi
  t.appendPlanar(20.0, Pose2(5, 5, 0));
  EXPECT_EQ(t.nearest(10.4, 0.5).value(), 0u);
  EXPECT_EQ(t.nearest(10.6, 0.5).value(), 1u);
  EXPECT_FALSE(t.nearest(15.0, 0.5).has_value());
  const eval::LookupTolerance tol{1e-4, 2.0};
  const auto mid = t.planarAt(10.5, tol);
  ASSERT_TRUE(mid);
  EXPECT_NEAR(mid->x, 1.0, 1e-12);
  EXPECT_NEAR(std::abs(mid->yaw), M_PI, 1e-9);
  EXPECT_FALSE(t.planarAt(15.0, tol));  // 9 s gap
  EXPECT_FALSE(t.planarAt(9.0, tol));   // before the start
  EXPECT_TRUE(t.planarAt(20.00005, tol));  // exact within tolerance
  EXPECT_NEAR(t.planarLength(), 2.0 + std::hypot(3.0, 5.0), 1e-12);
}

TEST(PlanarText, ReadsStampXYYawStrictly) {
  const auto t = eval::parsePlanarText("# stamp x y yaw\n1.5 2 3 0.25\n2.5 -1 0 -3.0\n", "p.txt");
  ASSERT_EQ(t.size(), 2u);
  EXPECT_NEAR(t[1].planar().yaw, -3.0, 1e-12);
  EXPECT_NEAR(t[0].t_world_body.y(), 3.0, 1e-12);
  try {
    eval::parsePlanarText("1 0 0 0\n0.5 0 0 0\n", "p.txt");
    FAIL();
  } catch (const common::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("p.txt: line 2: stamp"), std::string::npos) << e.what();
  }
  EXPECT_THROW(eval::parsePlanarText("1 0 0 0 0\n", "p.txt"), common::InputError);
}

TEST(Tum, ReadsGzippedFiles) {
  const auto dir = std::filesystem::temp_directory_path();
  const std::string plain = (dir / "slamnav_eval_gz.tum").string();
  eval::Trajectory t;
  for (int i = 0; i < 1000; ++i) t.appendPlanar(i * 0.1, Pose2(i, -i, 0.001 * i));
  eval::writeTum(plain, t);
  ASSERT_EQ(std::system(("gzip -kf " + plain).c_str()), 0);
  const auto back = eval::readTum(plain + ".gz");
  ASSERT_EQ(back.size(), 1000u);
  EXPECT_NEAR(back[999].planar().x, 999, 1e-9);
  // A cut gzip file is a truncation, not a shorter trajectory.
  const std::string cut = plain + ".cut.gz";
  ASSERT_EQ(std::system(("head -c 5000 " + plain + ".gz > " + cut).c_str()), 0);
  EXPECT_THROW(eval::readTum(cut), common::TruncatedInputError);
  std::filesystem::remove(cut);
  std::filesystem::remove(plain);
  std::filesystem::remove(plain + ".gz");
}
