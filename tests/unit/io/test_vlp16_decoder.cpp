// Our VLP-16 decoder (libs/io Vlp16Decoder.h) on MRPT's real VLP-16 recording:
// both firings of every block (twice MRPT 2.5.8's points, MRPT's a subset), exact
// per-firing times; and typed failures / dual-return handling on edited packets.
#include <gtest/gtest.h>
#include <mrpt/obs/CObservationVelodyneScan.h>
#include <mrpt/obs/CRawlog.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "slamnav/common/Error.h"
#include "slamnav/io/CloudPoints.h"
#include "slamnav/io/MeasurementStream.h"
#include "slamnav/io/Vlp16Decoder.h"

using namespace slamnav;
using namespace slamnav::io;
using mrpt::obs::CObservationVelodyneScan;

namespace {
const std::string kLog = std::string(SLAMNAV_MRPT_DATASETS) + "/test_velodyne_VLP16.rawlog";

Measurement firstSweep() {
  MeasurementStream s(kLog, IngestParams{});
  while (auto m = s.next())
    if (m->kind == SensorKind::Cloud3D) return *m;
  throw std::runtime_error("no sweep in " + kLog);
}

std::shared_ptr<CObservationVelodyneScan> copyOf(const Measurement& m) {
  auto v = std::dynamic_pointer_cast<CObservationVelodyneScan>(m.obs);
  return std::make_shared<CObservationVelodyneScan>(*v);
}

Measurement with(const Measurement& m, std::shared_ptr<CObservationVelodyneScan> v) {
  Measurement out = m;
  out.obs = std::move(v);
  return out;
}

std::uint8_t* bytes(CObservationVelodyneScan& v, std::size_t packet) {
  return reinterpret_cast<std::uint8_t*>(&v.scan_packets[packet]);
}
}  // namespace

TEST(Vlp16Decoder, RealRecordingGivesBothFiringsWithMrptsPointsASubset) {
  const Measurement m = firstSweep();
  const TimedCloud ours = timedCloudInSensorFrame(m);
  EXPECT_EQ(ours.decoder, "vlp16");
  EXPECT_TRUE(ours.warning.empty());
  // MRPT 2.5.8's decoder on the same packets (first firing of every block only).
  auto v = copyOf(m);
  CObservationVelodyneScan::TGeneratePointCloudParameters gp;
  gp.generatePerPointTimestamp = true;
  v->generatePointCloud(gp);
  const auto& pc = v->point_cloud;
  ASSERT_GT(pc.size(), 10000u);
  const double ratio = double(ours.xyz.cols()) / double(pc.size());
  EXPECT_GT(ratio, 1.9);
  EXPECT_LT(ratio, 2.1);
  // Every MRPT point is one of ours: same ring, same range within 1 mm, same
  // direction within what MRPT does differently: its sin/cos table steps 2 pi / 35999
  // (up to 0.01 deg off near azimuth 180 deg), it rounds the corrected azimuth to
  // 0.01 deg and interpolates with the packet's median block step instead of each
  // block's own step (the manual's; real steps jitter by a few 0.01 deg).
  std::map<int, std::vector<Eigen::Index>> by_ring;
  for (Eigen::Index i = 0; i < ours.xyz.cols(); ++i) by_ring[ours.ring[std::size_t(i)]].push_back(i);
  std::size_t matched = 0;
  double worst_range_mm = 0, worst_angle_deg = 0;
  std::vector<double> angles;
  for (std::size_t k = 0; k < pc.size(); ++k) {
    const Eigen::Vector3f q(pc.x[k], pc.y[k], pc.z[k]);
    double best = 1e9;
    Eigen::Index bi = -1;
    for (Eigen::Index i : by_ring[pc.laser_id[k]]) {
      const double d = (ours.xyz.col(i) - q).squaredNorm();
      if (d < best) best = d, bi = i;
    }
    ASSERT_GE(bi, 0);
    const Eigen::Vector3f p = ours.xyz.col(bi);
    const double dr = std::abs(double(p.norm()) - double(q.norm())) * 1000;
    const double ang = std::acos(std::clamp(double(p.normalized().dot(q.normalized())), -1.0, 1.0)) * 180 / M_PI;
    worst_range_mm = std::max(worst_range_mm, dr);
    worst_angle_deg = std::max(worst_angle_deg, ang);
    angles.push_back(ang);
    matched += dr < 1.0 && ang < 0.05;
  }
  EXPECT_EQ(matched, pc.size());
  EXPECT_LT(worst_range_mm, 1.0);
  EXPECT_LT(worst_angle_deg, 0.05);
  std::sort(angles.begin(), angles.end());
  EXPECT_LT(angles[angles.size() / 2], 0.008);  // typically the table step and rounding only
  // Points of one sweep: every ring, times monotonic in packet order, spanning ~0.1 s.
  ASSERT_EQ(ours.time_s.size(), std::size_t(ours.xyz.cols()));
  EXPECT_EQ(*std::max_element(ours.ring.begin(), ours.ring.end()), 15);
  for (std::size_t i = 1; i < ours.time_s.size(); ++i) ASSERT_GE(ours.time_s[i], ours.time_s[i - 1]) << i;
  const double span = ours.time_s.back() - ours.time_s.front();
  EXPECT_NEAR(span, 75 * 1.327104e-3, 2.5e-3);  // 75 packets
  // The packets' clock agrees with the stamp here: the first firing is at the stamp.
  EXPECT_NEAR(ours.time_s.front(), 0.0, 1e-5);
  // Distinct firing times within a packet: 24 firing sequences x 16 channels.
  std::vector<float> t(ours.time_s.begin(), ours.time_s.end());
  t.erase(std::unique(t.begin(), t.end()), t.end());
  EXPECT_GT(t.size(), 75u * 24 * 8);
  EXPECT_EQ(cloudPointsInSensorFrame(m).cols(), ours.xyz.cols());
}

TEST(Vlp16Decoder, ExactFiringTimesAndAzimuthInterpolation) {
  // One hand-made packet: block azimuths 0, 40, 80 ... (0.4 deg steps), every return 10 m.
  std::vector<std::uint8_t> pkt(kVlp16PacketBytes, 0);
  for (int b = 0; b < 12; ++b) {
    std::uint8_t* blk = pkt.data() + b * 100;
    blk[0] = 0xFF, blk[1] = 0xEE;
    blk[2] = std::uint8_t((b * 40) & 0xFF), blk[3] = std::uint8_t((b * 40) >> 8);
    for (int r = 0; r < 32; ++r) blk[4 + 3 * r] = 0x88, blk[5 + 3 * r] = 0x13, blk[6 + 3 * r] = 7;  // 5000 x 2 mm
  }
  pkt[1204] = 0x37, pkt[1205] = 0x22;
  const Vlp16Points p = decodeVlp16(pkt.data(), 1, vlp16DatasheetCalibration());
  ASSERT_EQ(p.xyz.cols(), 12 * 32);
  // Block 3, second firing, channel 5: t = 3 * 110.592 + 55.296 + 5 * 2.304 us.
  const std::size_t i = 3 * 32 + 16 + 5;
  EXPECT_NEAR(p.time_s[i], (3 * 110.592 + 55.296 + 5 * 2.304) * 1e-6, 1e-9);
  EXPECT_EQ(p.ring[i], 5);
  const double az_units = 120 + 40 * (55.296 + 5 * 2.304) / 110.592;
  EXPECT_NEAR(p.azimuth_rad[i], az_units * M_PI / 18000, 1e-6);
  // Laser 5 of the datasheet: +5 deg, vertical offset -3.7 mm; 10 m range.
  const double a = az_units * M_PI / 18000, w = 5 * M_PI / 180;
  EXPECT_NEAR(p.xyz(0, Eigen::Index(i)), 10 * std::cos(w) * std::cos(a), 1e-5);
  EXPECT_NEAR(p.xyz(1, Eigen::Index(i)), -10 * std::cos(w) * std::sin(a), 1e-5);
  EXPECT_NEAR(p.xyz(2, Eigen::Index(i)), 10 * std::sin(w) - 0.0037, 1e-5);
  EXPECT_FLOAT_EQ(p.intensity[i], 7.0f);
  // The last block interpolates with the previous step.
  EXPECT_NEAR(p.azimuth_rad[11 * 32 + 31], (440 + 40 * (55.296 + 15 * 2.304) / 110.592) * M_PI / 18000, 1e-6);
  // Range gate: 10 m returns are dropped below an 11 m minimum.
  EXPECT_EQ(decodeVlp16(pkt.data(), 1, vlp16DatasheetCalibration(), {11.0, 100.0}).xyz.cols(), 0);
  EXPECT_EQ(vlp16ReturnCount(pkt.data(), 1), 12u * 32);
}

TEST(Vlp16Decoder, DualReturnKeepsBothReturnsOnceAndSharesTheFiringTime) {
  std::vector<std::uint8_t> pkt(kVlp16PacketBytes, 0);
  for (int b = 0; b < 12; ++b) {
    std::uint8_t* blk = pkt.data() + b * 100;
    const int az = (b / 2) * 80;  // a pair of blocks per firing, 0.8 deg per pair
    blk[0] = 0xFF, blk[1] = 0xEE, blk[2] = std::uint8_t(az & 0xFF), blk[3] = std::uint8_t(az >> 8);
    for (int r = 0; r < 32; ++r) {
      // Last return 10 m; the strongest block: 6 m for channel 0, else the same return.
      const int units = (b % 2 == 1 && r % 16 == 0) ? 3000 : 5000;
      blk[4 + 3 * r] = std::uint8_t(units & 0xFF), blk[5 + 3 * r] = std::uint8_t(units >> 8);
    }
  }
  pkt[1204] = 0x39, pkt[1205] = 0x22;
  const Vlp16Points p = decodeVlp16(pkt.data(), 1, vlp16DatasheetCalibration());
  EXPECT_EQ(p.dual_return_packets, 1u);
  // 6 firings x 32 last returns + the 6 x 2 distinct strongest returns of channel 0.
  ASSERT_EQ(p.xyz.cols(), 6 * 32 + 6 * 2);
  // Firing pair 2 (blocks 4, 5): both returns of channel 0, first firing, at the same time.
  std::vector<std::size_t> at;
  const float t = float((2 * 110.592) * 1e-6);
  for (std::size_t i = 0; i < p.time_s.size(); ++i)
    if (std::abs(p.time_s[i] - t) < 1e-9f && p.ring[i] == 0) at.push_back(i);
  ASSERT_EQ(at.size(), 2u);
  EXPECT_NEAR(p.xyz.col(Eigen::Index(at[0])).norm(), 10.0, 0.02);
  EXPECT_NEAR(p.xyz.col(Eigen::Index(at[1])).norm(), 6.0, 0.02);
}

TEST(Vlp16Decoder, MalformedPacketsAreTypedErrorsNamingRecordAndPacket) {
  const Measurement m = firstSweep();
  {
    auto v = copyOf(m);
    bytes(*v, 7)[300] = 0xDD;  // block 3 of packet 7: lower-bank flag
    try {
      timedCloudInSensorFrame(with(m, v));
      FAIL() << "no error";
    } catch (const common::InputError& e) {
      EXPECT_EQ(e.record(), m.record);
      EXPECT_NE(std::string(e.what()).find("packet 7"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("block 3"), std::string::npos) << e.what();
    }
  }
  {
    auto v = copyOf(m);
    bytes(*v, 2)[1204] = 0x42;
    EXPECT_THROW(timedCloudInSensorFrame(with(m, v)), common::InputError);
  }
  {
    auto v = copyOf(m);  // packet 10's stamp 2 s later: a gap inside one sweep
    std::uint8_t* b = bytes(*v, 10);
    std::uint32_t us = std::uint32_t(b[1200]) | (std::uint32_t(b[1201]) << 8) | (std::uint32_t(b[1202]) << 16) |
                       (std::uint32_t(b[1203]) << 24);
    us += 2000000;
    for (int i = 0; i < 4; ++i) b[1200 + i] = std::uint8_t(us >> (8 * i));
    EXPECT_THROW(timedCloudInSensorFrame(with(m, v)), common::InputError);
  }
  {
    auto v = copyOf(m);  // another model (HDL-32E id): MRPT's decoder, with a warning
    for (auto& pk : v->scan_packets) reinterpret_cast<std::uint8_t*>(&pk)[1205] = 0x21;
    const TimedCloud c = timedCloudInSensorFrame(with(m, v));
    EXPECT_EQ(c.decoder, "mrpt");
    EXPECT_NE(c.warning.find("not a VLP-16"), std::string::npos);
  }
}

TEST(Vlp16FiringHalf, SplitsAlternateFiringsEvenWithDroppedReturns) {
  // Four firings of 16 channels in decode order; firing 2 lost channels 0..3 and firing 3 channel 15.
  std::vector<std::uint8_t> ring;
  for (int f = 0; f < 4; ++f)
    for (int c = 0; c < 16; ++c) {
      if ((f == 2 && c < 4) || (f == 3 && c == 15)) continue;
      ring.push_back(std::uint8_t(c));
    }
  const std::vector<int> even = slamnav::io::vlp16FiringHalf(ring, 0), odd = slamnav::io::vlp16FiringHalf(ring, 1);
  ASSERT_EQ(even.size(), 16u + 12u);
  ASSERT_EQ(odd.size(), 16u + 15u);
  EXPECT_EQ(even.front(), 0);
  EXPECT_EQ(even[16], 32);  // firing 2 starts at index 32 with channel 4
  EXPECT_EQ(ring[std::size_t(even[16])], 4);
  EXPECT_EQ(odd.front(), 16);
  EXPECT_EQ(odd.back(), int(ring.size()) - 1);
  EXPECT_EQ(even.size() + odd.size(), ring.size());
}
