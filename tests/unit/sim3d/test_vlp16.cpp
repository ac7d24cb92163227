// VLP-16 packets decoded by MRPT's own CObservationVelodyneScan::generatePointCloud
// (built-in VLP-16 calibration) give back points on the world's surfaces:
// within millimetres for a static sensor, within the intra-packet motion for a
// moving one, and far off when the motion during the sweep is ignored.
#include <gtest/gtest.h>

#include <mrpt/obs/CObservationVelodyneScan.h>

#include <algorithm>
#include <cstring>
#include <set>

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
  const CObservationVelodyneScan obs = decode(sw, 1700000000.0);
  const auto& pc = obs.point_cloud;
  EXPECT_EQ(pc.size(), firstFiringReturns(sw));
  EXPECT_GT(sw.returns, 1.9 * pc.size());  // both firings are in the packets
  ASSERT_GT(pc.size(), 9000u);
  const Eigen::Isometry3d T_w_l = traj.pose(sw.stamp_s) * poseFromVector(noiseFree().pose_on_base);
  std::set<int> rings;
  double worst = 0;
  for (std::size_t i = 0; i < pc.size(); ++i) {
    const Eigen::Vector3d p = T_w_l * Eigen::Vector3d(pc.x[i], pc.y[i], pc.z[i]);
    worst = std::max(worst, surfaceDistance(p));
    rings.insert(pc.laser_id[i]);
  }
  EXPECT_LT(worst, 0.004);  // 2 mm range quantisation + float decoding
  EXPECT_EQ(rings.size(), 16u);
  // Per-point stamps (per packet in MRPT 2.5.8) span the sweep.
  const auto [lo, hi] = std::minmax_element(pc.timestamp.begin(), pc.timestamp.end());
  EXPECT_NEAR(mrpt::system::timeDifference(*lo, *hi), 0.0987, 0.002);
}

TEST(Vlp16, MovingSweepCarriesMotionDistortion) {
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
  const CObservationVelodyneScan obs = decode(sw, epoch);
  const auto& pc = obs.point_cloud;
  ASSERT_GT(pc.size(), 9000u);
  const Eigen::Isometry3d T_b_l = poseFromVector(noiseFree().pose_on_base);
  const Eigen::Isometry3d T_start = traj.pose(sw.stamp_s) * T_b_l;
  std::vector<double> with_time, without;
  for (std::size_t i = 0; i < pc.size(); ++i) {
    const double t = mrpt::Clock::toDouble(pc.timestamp[i]) - epoch;
    const Eigen::Vector3d p(pc.x[i], pc.y[i], pc.z[i]);
    with_time.push_back(surfaceDistance(traj.pose(t) * T_b_l * p));
    without.push_back(surfaceDistance(T_start * p));
  }
  std::sort(with_time.begin(), with_time.end());
  std::sort(without.begin(), without.end());
  // Per-packet stamps leave at most one packet (1.33 ms) of motion: 8 m/s and 0.8 rad/s at <= 40 m.
  EXPECT_LT(with_time.back(), 0.06);
  EXPECT_LT(with_time[with_time.size() / 2], 0.01);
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
