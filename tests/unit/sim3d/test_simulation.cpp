// End to end on a short scenario: the rawlog reads back through libs/io in
// time order with the configured rates, the ground truth has one pose per
// sweep, GPS in the rawlog matches the truth, the same seed gives the same
// bytes, and the effective configuration loads back as a scenario.
#include <gtest/gtest.h>

#include <mrpt/obs/CObservationGPS.h>
#include <mrpt/obs/CObservationIMU.h>
#include <mrpt/obs/CObservationVelodyneScan.h>
#include <mrpt/topography/conversions.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "slamnav/config/Loader.h"
#include "slamnav/io/MeasurementStream.h"
#include "slamnav/sim3d/Simulation.h"

using namespace slamnav;

namespace {
const char* kScenario = R"(
[scenario]
description = short test drive
seed = 3
start_epoch_s = 1700000000
max_duration_s = 3
[world]
boxes = 20 8 10 4 0 6 0   20 -8 10 4 0 6 0
cylinder_rows = 0 5 30 5 6 0.2 5
[trajectory]
segments = straight 20; left 90 10
cruise_speed_mps = 6
ramp_time_s = 1
static_start_s = 0.5
[gps]
enabled = true
rate_hz = 10
horizontal_sigma_m = 0
vertical_sigma_m = 0
outlier_probability = 0
)";

std::string tmp(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("sim3d_" + name)).string();
}

sim3d::Scenario3D scenario() {
  config::Loader loader(config::IniFile::fromString(kScenario, "3d-test.ini"));
  return sim3d::loadScenario3D(loader);
}

std::string slurp(const std::string& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct Stamped {
  double t;
  Eigen::Isometry3d T;
};
std::vector<Stamped> readTum(const std::string& p) {
  std::vector<Stamped> out;
  std::ifstream in(p);
  double t, x, y, z, qx, qy, qz, qw;
  while (in >> t >> x >> y >> z >> qx >> qy >> qz >> qw) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = Eigen::Quaterniond(qw, qx, qy, qz).toRotationMatrix();
    T.translation() = Eigen::Vector3d(x, y, z);
    out.push_back({t, T});
  }
  return out;
}
}  // namespace

TEST(Simulation, RawlogReadsBackInTimeOrderWithTheConfiguredRates) {
  const auto s = scenario();
  const auto out = sim3d::defaultOutputs(tmp("a.rawlog"));
  const auto rep = sim3d::simulate(s, out, nullptr);
  EXPECT_EQ(rep.sweeps, 30u);
  EXPECT_EQ(rep.imu_samples, 600u);
  EXPECT_EQ(rep.gps_fixes, 30u);
  EXPECT_EQ(rep.odometry_samples, 150u);
  EXPECT_FALSE(rep.stopped);

  io::MeasurementStream stream(out.rawlog, io::IngestParams{});
  std::map<io::SensorKind, int> count;
  double last = 0;
  const mrpt::topography::TGeodeticCoords origin(s.gps.origin[0], s.gps.origin[1], s.gps.origin[2]);
  const auto gt_imu = readTum(out.gt_imu_tum);
  while (auto m = stream.next()) {
    ++count[m->kind];
    EXPECT_GE(m->stamp_s, last);
    last = m->stamp_s;
    if (m->kind == io::SensorKind::Cloud3D) {
      auto* v = dynamic_cast<mrpt::obs::CObservationVelodyneScan*>(m->obs.get());
      ASSERT_TRUE(v);
      EXPECT_NEAR(m->T_base_sensor.translation().z(), 1.8, 1e-9);
      v->generatePointCloud();
      EXPECT_GT(v->point_cloud.size(), 5000u);  // a small open world: mostly ground
    }
    if (m->kind == io::SensorKind::Gnss) {  // noise off: GGA decodes onto the true antenna
      auto* g = dynamic_cast<mrpt::obs::CObservationGPS*>(m->obs.get());
      ASSERT_TRUE(g && g->hasMsgClass<mrpt::obs::gnss::Message_NMEA_GGA>());
      const auto& f = g->getMsgByClass<mrpt::obs::gnss::Message_NMEA_GGA>().fields;
      mrpt::math::TPoint3D enu;
      mrpt::topography::geodeticToENU_WGS84({f.latitude_degrees, f.longitude_degrees, f.altitude_meters}, enu, origin);
      const auto k = std::size_t(std::lround((m->stamp_s - s.scenario.start_epoch_s) * s.imu.rate_hz));
      ASSERT_LT(k, gt_imu.size());
      ASSERT_NEAR(gt_imu[k].t, m->stamp_s, 1e-6);
      const Eigen::Vector3d antenna = gt_imu[k].T * Eigen::Vector3d(s.gps.antenna_on_base.data());
      EXPECT_LT((Eigen::Vector3d(enu.x, enu.y, enu.z) - antenna).norm(), 0.005);  // NMEA resolution
    }
  }
  EXPECT_EQ(count[io::SensorKind::Cloud3D], 30);
  EXPECT_EQ(count[io::SensorKind::Imu], 600);
  EXPECT_EQ(count[io::SensorKind::Gnss], 30);
  EXPECT_EQ(count[io::SensorKind::WheelOdometry], 150);
  EXPECT_EQ(readTum(out.gt_tum).size(), 30u);
  EXPECT_EQ(gt_imu.size(), 600u);
  // The effective configuration is a complete scenario again.
  EXPECT_NO_THROW(sim3d::loadScenario3D(out.effective_ini));
}

TEST(Simulation, SameSeedSameBytesOtherSeedOtherNoise) {
  auto s = scenario();
  s.scenario.max_duration_s = 0.5;
  const auto a = sim3d::defaultOutputs(tmp("s1.rawlog")), b = sim3d::defaultOutputs(tmp("s2.rawlog")),
             c = sim3d::defaultOutputs(tmp("s3.rawlog"));
  sim3d::simulate(s, a, nullptr);
  sim3d::simulate(s, b, nullptr);
  s.scenario.seed = 4;
  sim3d::simulate(s, c, nullptr);
  EXPECT_TRUE(slurp(a.rawlog) == slurp(b.rawlog));
  EXPECT_FALSE(slurp(a.rawlog) == slurp(c.rawlog));
  EXPECT_TRUE(slurp(a.gt_tum) == slurp(c.gt_tum));  // the truth does not depend on the noise seed
}

TEST(Simulation, GzipOutputWhenTheNameSaysSo) {
  auto s = scenario();
  s.scenario.max_duration_s = 0.3;
  const auto out = sim3d::defaultOutputs(tmp("z.rawlog.gz"));
  sim3d::simulate(s, out, nullptr);
  const std::string bytes = slurp(out.rawlog);
  ASSERT_GT(bytes.size(), 2u);
  EXPECT_EQ(std::uint8_t(bytes[0]), 0x1f);
  EXPECT_EQ(std::uint8_t(bytes[1]), 0x8b);
}
