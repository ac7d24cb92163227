#include <gtest/gtest.h>

#include "slamnav/config/Loader.h"
#include "slamnav/imu/ImuParams.h"
#include "slamnav/imu/StaticInitializer.h"

using namespace slamnav;
using namespace slamnav::imu;

TEST(ImuParams, LoadStrictlyWithLocalGravity) {
  config::Loader l(config::IniFile::fromString(
      "[imu]\ngravity_mps2 = 9.798\nmax_sample_gap_s = 0.02\n"
      "[imu_noise]\ngyro_noise_density = 1e-3\n[imu_static_init]\nmin_duration_s = 2\n",
      "car.ini"));
  EXPECT_DOUBLE_EQ(l.load<ImuParams>("imu").gravity_mps2, 9.798);
  EXPECT_DOUBLE_EQ(l.load<ImuNoiseParams>("imu_noise").gyro_noise_density, 1e-3);
  EXPECT_DOUBLE_EQ(l.load<StaticInitParams>("imu_static_init").min_duration_s, 2.0);
  l.finish();
  EXPECT_DOUBLE_EQ(ImuParams{}.gravity_mps2, 9.80665);
}

TEST(ImuParams, UnknownKeyAndBadValueFail) {
  config::Loader a(config::IniFile::fromString("[imu]\ngravity = 9.8\n", "car.ini"));
  EXPECT_THROW(a.load<ImuParams>("imu"), common::ConfigError);
  config::Loader b(config::IniFile::fromString("[imu_noise]\naccel_noise_density = -1\n", "car.ini"));
  EXPECT_THROW(b.load<ImuNoiseParams>("imu_noise"), common::ConfigError);
}
