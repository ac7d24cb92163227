// GPS: NMEA sentences parsed by MRPT, converted geodetic -> ENU about the
// scenario origin, match the antenna's ground truth within the noise; outliers
// occur at the configured rate and size.
#include <gtest/gtest.h>

#include <mrpt/hwdrivers/CGPSInterface.h>
#include <mrpt/obs/CObservationGPS.h>
#include <mrpt/topography/conversions.h>

#include <cmath>

#include "slamnav/sim3d/GpsSimulator.h"

using namespace slamnav::sim3d;

namespace {
Trajectory drive() {
  TrajectoryParams p;
  p.segments = "straight 50; left 90 10; straight 50";
  p.cruise_speed_mps = 8;
  return Trajectory(p);
}

Eigen::Vector3d enuFromGga(const std::string& gga, const GpsParams& p) {
  mrpt::obs::CObservationGPS obs;
  EXPECT_TRUE(mrpt::hwdrivers::CGPSInterface::parse_NMEA(gga, obs)) << gga;
  const auto& f = obs.getMsgByClass<mrpt::obs::gnss::Message_NMEA_GGA>().fields;
  mrpt::topography::TGeodeticCoords g(f.latitude_degrees, f.longitude_degrees, f.altitude_meters);
  mrpt::math::TPoint3D enu;
  mrpt::topography::geodeticToENU_WGS84(g, enu, mrpt::topography::TGeodeticCoords(p.origin[0], p.origin[1], p.origin[2]));
  return {enu.x, enu.y, enu.z};
}
}  // namespace

TEST(GpsSim, GeodeticRoundTripIsExact) {
  const Geodetic o{32.06, 118.79, 12};
  const Eigen::Vector3d enu(350.2, -120.7, 3.3);
  EXPECT_LT((geodeticToEnu(enuToGeodetic(enu, o), o) - enu).norm(), 1e-6);
}

TEST(GpsSim, NoiseFreeNmeaDecodesToTheAntennaWithinMillimetres) {
  GpsParams p;
  p.enabled = true;
  p.horizontal_sigma_m = p.vertical_sigma_m = 0;
  p.outlier_probability = 0;
  const Trajectory traj = drive();
  GpsSimulator gps(p, 1);
  for (int k = 0; k < 40; ++k) {
    const GpsFix f = gps.next(traj, 1700000000.0);
    const Eigen::Vector3d enu = enuFromGga(f.gga, p);
    Eigen::Isometry3d T = traj.pose(f.stamp_s);
    const Eigen::Vector3d antenna = T * Eigen::Vector3d(p.antenna_on_base.data());
    EXPECT_LT((enu - antenna).head<2>().norm(), 0.005) << f.gga;
    EXPECT_NEAR(enu.z(), antenna.z(), 0.002);
  }
  // RMC parses too and carries the speed over ground.
  GpsSimulator g2(p, 1);
  GpsFix f;
  for (int k = 0; k < 30; ++k) f = g2.next(traj, 1700000000.0);  // t = 5.8 s, cruising
  mrpt::obs::CObservationGPS obs;
  ASSERT_TRUE(mrpt::hwdrivers::CGPSInterface::parse_NMEA(f.rmc, obs)) << f.rmc;
  const auto& rmc = obs.getMsgByClass<mrpt::obs::gnss::Message_NMEA_RMC>().fields;
  EXPECT_NEAR(rmc.speed_knots * 0.514444, traj.speed(f.stamp_s), 0.01);
  EXPECT_EQ(rmc.validity_char, 'A');
}

TEST(GpsSim, NoiseAndOutliersHaveTheConfiguredSize) {
  GpsParams p;
  p.enabled = true;
  p.rate_hz = 10;
  p.horizontal_sigma_m = 1.0;
  p.vertical_sigma_m = 2.0;
  p.outlier_probability = 0.05;
  p.outlier_magnitude_m = 20;
  TrajectoryParams tp;
  tp.segments = "straight 30";
  tp.static_start_s = 1000;
  const Trajectory traj(tp);
  GpsSimulator gps(p, 9);
  int n = 0, outliers = 0;
  double sh = 0, sv = 0;
  for (int k = 0; k < 4000; ++k) {
    const GpsFix f = gps.next(traj, 1700000000.0);
    const Eigen::Vector3d e = enuFromGga(f.gga, p) - f.true_enu_m;
    if (f.outlier) {
      ++outliers;
      EXPECT_GT(e.head<2>().norm(), 20 - 5.0);
      continue;
    }
    ++n;
    sh += e.head<2>().squaredNorm() / 2;
    sv += e.z() * e.z();
    EXPECT_DOUBLE_EQ(f.hdop, 0.5);  // 1 m / 2.5 m UERE, clamped to the receivers' floor of 0.5
  }
  EXPECT_NEAR(std::sqrt(sh / n), 1.0, 0.05);
  EXPECT_NEAR(std::sqrt(sv / n), 2.0, 0.1);
  EXPECT_NEAR(outliers / 4000.0, 0.05, 0.012);
}
