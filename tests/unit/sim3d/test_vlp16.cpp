// VLP-16 packets decoded by our decoder (libs/io Vlp16Decoder.h, both firings,
// exact firing times) give back the simulator's ray hits: within the 2 mm range
// resolution for a static sensor and for a moving one (each point placed with
// the true pose at its decoded firing time), far off when the motion during the
// sweep is ignored. MRPT 2.5.8's own decoder reads half of the returns.
#include <gtest/gtest.h>

#include <mrpt/obs/CObservationVelodyneScan.h>

#include <algorithm>
#include <cstring>
#include <set>

#include "slamnav/io/Vlp16Decoder.h"
#include "slamnav/sim3d/Vlp16.h"

using namespace slamnav::sim3d;
using mrpt::obs::CObservationVelodyneScan;

namespace {
constexpr double kX = 40, kY = 30;  // room half sizes (inner faces)

World room() {
  std::vector<Box> walls{{{kX + 0.5, 0}, {0.5, kY + 1}, 0, 15, 0},
                         {{-kX - 0.5, 0}, {0.5, kY + 1}, 0, 15, 0},
                         {{0, kY + 0.5}, {kX + 1, 0.5}, 0, 15, 0},
                         {{0, -kY - 0.5}, {kX + 1, 0.5}, 0, 15, 0}};
  std::vector<Cylinder> poles{{{5, 3}, 0.3, 0, 6}};
  return World(walls, poles, {Plane{Eigen::Vector3d::UnitZ(), 0}}, 4.0);
}

// Distance of a world point to the nearest surface of room().
double surfaceDistance(const Eigen::Vector3d& p) {
  double d = std::abs(p.z());
  d = std::min({d, std::abs(p.x() - kX), std::abs(p.x() + kX), std::abs(p.y() - kY), std::abs(p.y() + kY)});
  d = std::min(d, std::abs(std::hypot(p.x() - 5, p.y() - 3) - 0.3));
  return d;
}

CObservationVelodyneScan decode(const Vlp16Sweep& sw, double epoch_s) {
  CObservationVelodyneScan obs;
  obs.timestamp = mrpt::Clock::fromDouble(epoch_s + sw.stamp_s);
  obs.calibration = mrpt::obs::VelodyneCalibration::LoadDefaultCalibration("VLP16");
  obs.minRange = 1.0;
  obs.maxRange = 100;
  obs.scan_packets.resize(sw.packets.size());
  for (std::size_t i = 0; i < sw.packets.size(); ++i) std::memcpy(&obs.scan_packets[i], sw.packets[i].data(), 1206);
  CObservationVelodyneScan::TGeneratePointCloudParameters gp;
  gp.generatePerPointTimestamp = true;
  gp.generatePerPointAzimuth = true;
  obs.generatePointCloud(gp);
  return obs;
}

// MRPT 2.5.8's decoder reads only the first firing sequence of each block
// (its channel loop stops at SCANS_PER_FIRING = 16), so it returns the
// non-zero returns among channels 0..15 of every block.
std::size_t firstFiringReturns(const Vlp16Sweep& sw) {
  std::size_t n = 0;
  for (const auto& pkt : sw.packets)
    for (int b = 0; b < 12; ++b)
      for (int k = 0; k < 16; ++k) n += (pkt[b * 100 + 4 + 3 * k] | pkt[b * 100 + 5 + 3 * k]) != 0;
  return n;
}

// Our decoder with the calibration the simulator uses (MRPT's built-in VLP16 table).
slamnav::io::Vlp16Points decodeOurs(const Vlp16Sweep& sw) {
  std::vector<slamnav::io::Vlp16Laser> calib;
  for (const LaserCalib& l : vlp16Calibration())
    calib.push_back({l.vertical_rad, l.vertical_offset_m, l.horizontal_offset_m, l.distance_correction_m, 0.0});
  return slamnav::io::decodeVlp16(sw.packets[0].data(), sw.packets.size(), calib, {1.0, 100.0});
}

LidarParams noiseFree() {
  LidarParams p;
  p.range_noise_m = 0;
  p.pose_on_base = {0.2, 0, 1.8, 0, 0, 0};
  return p;
}
}  // namespace

TEST(Vlp16, PacketLayoutIsTheUdpPayload) {
  TrajectoryParams tp;
  const Trajectory traj(tp);
  const Vlp16Simulator lidar(noiseFree(), 1);
  const Vlp16Sweep sw = lidar.sweep(0, room(), traj, 1700000000.0);
  ASSERT_GE(sw.packets.size(), 75u);  // 0.1 s / 1.327 ms
  ASSERT_LE(sw.packets.size(), 76u);
  const auto& p = sw.packets[0];
  for (int b = 0; b < 12; ++b) {
    EXPECT_EQ(p[b * 100], 0xFF);
    EXPECT_EQ(p[b * 100 + 1], 0xEE);
  }
  EXPECT_EQ(p[1204], 0x37);
  EXPECT_EQ(p[1205], 0x22);
  // Block azimuths advance ~0.4 deg (10 Hz) and the stamps by 1327 us per packet.
  const int az0 = p[2] | (p[3] << 8), az1 = p[102] | (p[103] << 8);
  EXPECT_NEAR((az1 - az0 + 36000) % 36000, 39.8, 1.0);
  auto us = [](const Vlp16Packet& q) { return std::uint32_t(q[1200] | (q[1201] << 8) | (q[1202] << 16) | (q[1203] << 24)); };
  EXPECT_NEAR(double(us(sw.packets[1]) - us(sw.packets[0])), 1327.104, 1.0);
}

TEST(Vlp16, StaticSweepDecodesOntoTheSurfaces) {
  TrajectoryParams tp;
  tp.start = {-10, -5, 30};
  const Trajectory traj(tp);  // at rest for static_start_s
  const Vlp16Simulator lidar(noiseFree(), 1);
  const Vlp16Sweep sw = lidar.sweep(3, room(), traj, 1700000000.0);
  const auto ours = decodeOurs(sw);
  EXPECT_EQ(std::size_t(ours.xyz.cols()), sw.returns);  // every return written, both firings
  ASSERT_GT(ours.xyz.cols(), 18000);
  const Eigen::Isometry3d T_w_l = traj.pose(sw.stamp_s) * poseFromVector(noiseFree().pose_on_base);
  std::set<int> rings;
  double worst = 0;
  for (Eigen::Index i = 0; i < ours.xyz.cols(); ++i) {
    worst = std::max(worst, surfaceDistance(T_w_l * ours.xyz.col(i).cast<double>()));
    rings.insert(ours.ring[std::size_t(i)]);
  }
  EXPECT_LT(worst, 0.0015);  // 2 mm range units (1 mm rounding) + float decoding
  EXPECT_EQ(rings.size(), 16u);
  // Exact firing times span the sweep: 75-76 packets of 1.327 ms.
  EXPECT_NEAR(ours.time_s.back() - ours.time_s.front(), sw.packets.size() * 1.327104e-3 - 20.736e-6, 1e-5);  // last: block 11, firing 1, channel 15
  // MRPT 2.5.8: the first firing sequence of each block only, within its table's 0.01 deg.
  const CObservationVelodyneScan obs = decode(sw, 1700000000.0);
  const auto& pc = obs.point_cloud;
  EXPECT_EQ(pc.size(), firstFiringReturns(sw));
  EXPECT_GT(sw.returns, 1.9 * pc.size());
  double worst_mrpt = 0;
  for (std::size_t i = 0; i < pc.size(); ++i)
    worst_mrpt = std::max(worst_mrpt, surfaceDistance(T_w_l * Eigen::Vector3d(pc.x[i], pc.y[i], pc.z[i])));
  EXPECT_LT(worst_mrpt, 0.012);  // <= 1.75e-4 rad at <= 55 m
}

TEST(Vlp16, MovingSweepDecodesOntoTheRayHitsAtTheFiringTimes) {
  TrajectoryParams tp;
  tp.start = {-10, -10, 0};
  tp.segments = "straight 5; left 90 10; straight 30";
  tp.cruise_speed_mps = 8;
  tp.ramp_time_s = 0.5;
  tp.static_start_s = 0;
  const Trajectory traj(tp);
  const Vlp16Simulator lidar(noiseFree(), 1);
  const double epoch = 1700000000.0;
  const Vlp16Sweep sw = lidar.sweep(10, room(), traj, epoch);  // t = 1.0 .. 1.1 s: 8 m/s in the turn
  ASSERT_GT(traj.speed(sw.stamp_s), 7.9);
  const auto ours = decodeOurs(sw);
  ASSERT_GT(ours.xyz.cols(), 18000);
  const Eigen::Isometry3d T_b_l = poseFromVector(noiseFree().pose_on_base);
  const Eigen::Isometry3d T_start = traj.pose(sw.stamp_s) * T_b_l;
  std::vector<double> with_time, without;
  for (Eigen::Index i = 0; i < ours.xyz.cols(); ++i) {
    const double t = sw.stamp_s + ours.time_s[std::size_t(i)];
    const Eigen::Vector3d p = ours.xyz.col(i).cast<double>();
    with_time.push_back(surfaceDistance(traj.pose(t) * T_b_l * p));
    without.push_back(surfaceDistance(T_start * p));
  }
  std::sort(with_time.begin(), with_time.end());
  std::sort(without.begin(), without.end());
  // Exact per-firing times: the ray hits within the range resolution (the simulator
  // interpolates the pose linearly within a 110 us block: sub-millimetre at 8 m/s).
  EXPECT_LT(with_time.back(), 0.002);
  // Ignoring the motion during the sweep is visibly wrong (up to 0.8 m of travel).
  EXPECT_GT(without[without.size() * 9 / 10], 0.2);
}

TEST(Vlp16, SameSeedSamePackets) {
  TrajectoryParams tp;
  const Trajectory traj(tp);
  const World w = room();
  const Vlp16Simulator a(LidarParams{}, 5), b(LidarParams{}, 5), c(LidarParams{}, 6);
  EXPECT_EQ(a.sweep(2, w, traj, 0).packets, b.sweep(2, w, traj, 0).packets);
  EXPECT_NE(a.sweep(2, w, traj, 0).packets, c.sweep(2, w, traj, 0).packets);
}
