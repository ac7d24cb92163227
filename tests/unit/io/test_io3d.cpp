// 3D ingestion: per-point time and ring of real VLP-16 packets, GNSS fixes to
// local ENU, and the IMU-rate check.
#include <gtest/gtest.h>
#include <mrpt/obs/CObservationGPS.h>

#include <algorithm>
#include <cmath>

#include "slamnav/io/CloudPoints.h"
#include "slamnav/io/GnssFix.h"
#include "slamnav/io/ImuRateCheck.h"
#include "slamnav/io/MeasurementStream.h"

using namespace slamnav::io;

TEST(TimedCloud, Vlp16PacketsGivePerPointTimeAndRing) {
  MeasurementStream s(std::string(SLAMNAV_MRPT_DATASETS) + "/test_velodyne_VLP16.rawlog", IngestParams{});
  int clouds = 0;
  while (auto m = s.next()) {
    if (m->kind != SensorKind::Cloud3D) continue;
    const TimedCloud c = timedCloudInSensorFrame(*m);
    ASSERT_GT(c.xyz.cols(), 1000);
    ASSERT_EQ(c.time_s.size(), static_cast<std::size_t>(c.xyz.cols()));
    ASSERT_EQ(c.ring.size(), static_cast<std::size_t>(c.xyz.cols()));
    const auto [tmin, tmax] = std::minmax_element(c.time_s.begin(), c.time_s.end());
    // A VLP-16 sweep lasts ~0.1 s (600 rpm); times are relative to the stamp.
    EXPECT_GT(*tmax - *tmin, 0.01);
    EXPECT_LT(*tmax - *tmin, 0.25);
    EXPECT_LT(std::abs(*tmin), 1.0);
    EXPECT_LE(*std::max_element(c.ring.begin(), c.ring.end()), 15);
    // The same points as the time-less decoder.
    EXPECT_EQ(cloudPointsInSensorFrame(*m).cols(), c.xyz.cols());
    ++clouds;
  }
  EXPECT_GT(clouds, 0);
}

namespace {
Measurement gpsMeasurement(const std::shared_ptr<mrpt::obs::CObservationGPS>& g) {
  Measurement m;
  m.kind = SensorKind::Gnss;
  m.obs = g;
  return m;
}
std::shared_ptr<mrpt::obs::CObservationGPS> gga(double lat, double lon, double alt, int quality) {
  auto g = std::make_shared<mrpt::obs::CObservationGPS>();
  mrpt::obs::gnss::Message_NMEA_GGA msg;
  msg.fields.latitude_degrees = lat;
  msg.fields.longitude_degrees = lon;
  msg.fields.altitude_meters = alt;
  msg.fields.fix_quality = quality;
  msg.fields.thereis_HDOP = true;
  msg.fields.HDOP = 0.9f;
  g->setMsg(msg);
  return g;
}
}  // namespace

TEST(GnssFix, GgaToLocalEnuAboutFirstFix) {
  LocalEnuFrame enu;
  const auto f0 = gnssFix(gpsMeasurement(gga(36.7, -4.4, 50.0, 1)));
  ASSERT_TRUE(f0);
  EXPECT_EQ(f0->message, "GGA");
  EXPECT_NEAR(enu.toEnu(*f0).norm(), 0.0, 1e-6);
  // 0.001 deg of latitude ~ 110.9 m north at 36.7 deg; 0.001 deg of longitude ~ 89.4 m east.
  const auto fn = gnssFix(gpsMeasurement(gga(36.701, -4.4, 52.0, 4)));
  const Eigen::Vector3d n = enu.toEnu(*fn);
  EXPECT_NEAR(n.x(), 0.0, 0.01);
  EXPECT_NEAR(n.y(), 110.9, 0.3);
  EXPECT_NEAR(n.z(), 2.0, 0.01);
  const Eigen::Vector3d e = enu.toEnu(*gnssFix(gpsMeasurement(gga(36.7, -4.399, 50.0, 1))));
  EXPECT_NEAR(e.x(), 89.4, 0.3);
  EXPECT_NEAR(e.y(), 0.0, 0.01);
}

TEST(GnssFix, InvalidGgaFallsBackToRmcWithoutAltitude) {
  auto g = gga(10, 20, 30, 0);  // quality 0 = invalid
  mrpt::obs::gnss::Message_NMEA_RMC rmc;
  rmc.fields.latitude_degrees = 10.0;
  rmc.fields.longitude_degrees = 20.0;
  rmc.fields.validity_char = 'A';
  g->setMsg(rmc);
  const auto f = gnssFix(gpsMeasurement(g));
  ASSERT_TRUE(f);
  EXPECT_EQ(f->message, "RMC");
  EXPECT_FALSE(f->has_altitude);
  auto none = std::make_shared<mrpt::obs::CObservationGPS>();
  EXPECT_FALSE(gnssFix(gpsMeasurement(none)));
  EXPECT_FALSE(gnssFix(gpsMeasurement(gga(1, 2, 3, 0))));
}

TEST(ImuRateCheck, WarnsBelowTwiceTheLidarRate) {
  auto report = [](double imu_hz) {
    StreamReport r;
    LabelStats& imu = r.labelStats("imu", SensorKind::Imu);
    imu.delivered = 101;
    imu.first_s = 0;
    imu.last_s = 100.0 / imu_hz;
    LabelStats& lidar = r.labelStats("velodyne", SensorKind::Cloud3D);
    lidar.delivered = 11;
    lidar.first_s = 0;
    lidar.last_s = 1.0;
    return r;
  };
  const auto ok = checkImuRates(report(200));
  ASSERT_EQ(ok.size(), 1u);
  EXPECT_TRUE(ok[0].ok);
  const auto slow = checkImuRates(report(15));
  ASSERT_EQ(slow.size(), 1u);
  EXPECT_FALSE(slow[0].ok);
  EXPECT_NE(slow[0].message.find("below 2x"), std::string::npos);
  EXPECT_TRUE(checkImuRates(StreamReport{}).empty());
}
