#include "slamnav/sim3d/Vlp16.h"

#include <mrpt/obs/VelodyneCalibration.h>

#include <algorithm>
#include <cmath>
#include <future>
#include <random>

namespace slamnav::sim3d {

namespace {
constexpr int kBlocks = 12, kChannels = 16, kRotationUnits = 36000;

void put16(std::uint8_t* p, std::uint16_t v) {  // little endian, as on the wire
  p[0] = std::uint8_t(v & 0xFF);
  p[1] = std::uint8_t(v >> 8);
}

// Unit direction (cos a, -sin a) of an azimuth in 0.01 deg units (it runs
// clockwise seen from above; MRPT's sensor frame has y = -sin).
Eigen::Vector2d azimuthDirection(double azimuth_units) {
  const double a = azimuth_units * (2 * M_PI / kRotationUnits);
  return {std::cos(a), -std::sin(a)};
}
}  // namespace

void LidarParams::validate() const {
  if (pose_on_base.size() != 6) throw config::InvalidParam("pose_on_base", "needs x_m y_m z_m roll_deg pitch_deg yaw_deg");
  if (min_range_m >= max_range_m) throw config::InvalidParam("min_range_m", "must be below max_range_m");
}

std::vector<LaserCalib> vlp16Calibration() {
  const auto& c = mrpt::obs::VelodyneCalibration::LoadDefaultCalibration("VLP16");
  std::vector<LaserCalib> out;
  for (const auto& l : c.laser_corrections)
    out.push_back({l.verticalCorrection * M_PI / 180, l.distanceCorrection, l.verticalOffsetCorrection,
                   l.horizontalOffsetCorrection});
  return out;
}

Vlp16Simulator::Vlp16Simulator(const LidarParams& p, std::uint64_t seed)
    : p_(p), T_base_lidar_(poseFromVector(p.pose_on_base)), calib_(vlp16Calibration()), seed_(seed) {}

Vlp16Sweep Vlp16Simulator::sweep(std::size_t n, const World& world, const Trajectory& traj, double epoch_s) const {
  const double period_us = 1e6 / p_.rate_hz;
  const auto k0 = std::size_t(std::ceil(n * period_us / kPacketPeriod_us - 1e-9));
  const auto k1 = std::size_t(std::ceil((n + 1) * period_us / kPacketPeriod_us - 1e-9));
  Vlp16Sweep out;
  out.stamp_s = k0 * kPacketPeriod_us * 1e-6;
  out.packets.resize(k1 - k0);
  // Packets are independent (each has its own noise stream): two halves in parallel.
  auto run = [&](std::size_t a, std::size_t b) {
    std::size_t returns = 0;
    for (std::size_t k = a; k < b; ++k) out.packets[k - k0] = packet(k, world, traj, epoch_s, returns);
    return returns;
  };
  const std::size_t mid = k0 + (k1 - k0) / 2;
  auto second = std::async(std::launch::async, run, mid, k1);
  out.returns = run(k0, mid);
  out.returns += second.get();
  return out;
}

Vlp16Packet Vlp16Simulator::packet(std::size_t k, const World& world, const Trajectory& traj, double epoch_s,
                                   std::size_t& returns) const {
  std::mt19937_64 rng(seed_ * 0x9E3779B97F4A7C15ull + k);  // per packet: independent of threading
  std::normal_distribution<double> noise(0.0, p_.range_noise_m);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  const double t_pkt_us = k * kPacketPeriod_us;
  Vlp16Packet pkt{};
  // 1. Block azimuths: the head's angle at each block start (clockwise, 0.01 deg).
  int rot[kBlocks];
  for (int b = 0; b < kBlocks; ++b) {
    const double t_s = (t_pkt_us + b * kBlockPeriod_us) * 1e-6;
    const double turns = t_s * p_.rate_hz;
    rot[b] = int(std::llround((turns - std::floor(turns)) * kRotationUnits)) % kRotationUnits;
  }
  // 2. A channel's azimuth is what a decoder interpolates (VLP-16 manual §9.6,
  // libs/io Vlp16Decoder.h): the block's azimuth plus its step to the next block
  // (the last block: the previous step) times the channel's share of the block.
  int steps[kBlocks];
  for (int b = 0; b < kBlocks; ++b)
    steps[b] = b + 1 < kBlocks ? (kRotationUnits + rot[b + 1] - rot[b]) % kRotationUnits
                               : (kRotationUnits + rot[b] - rot[b - 1]) % kRotationUnits;
  // 3. Sensor poses at the block starts (and one past), interpolated per channel.
  Eigen::Isometry3d T_w_l[kBlocks + 1];
  for (int b = 0; b <= kBlocks; ++b) T_w_l[b] = traj.pose((t_pkt_us + b * kBlockPeriod_us) * 1e-6) * T_base_lidar_;
  for (int b = 0; b < kBlocks; ++b) {
    std::uint8_t* blk = pkt.data() + b * 100;
    put16(blk, 0xEEFF);  // bytes FF EE
    put16(blk + 2, std::uint16_t(rot[b]));
    const Eigen::Quaterniond q0(T_w_l[b].linear()), q1(T_w_l[b + 1].linear());
    for (int f = 0; f < 2; ++f)
      for (int c = 0; c < kChannels; ++c) {
        const double dt_us = f * kFiringPeriod_us + c * kChannelPeriod_us;
        const double a = dt_us / kBlockPeriod_us;
        const LaserCalib& lc = calib_[c];
        const Eigen::Vector2d h = azimuthDirection(rot[b] + steps[b] * a);  // (cos, -sin)
        const double cv = std::cos(lc.vertical_rad), sv = std::sin(lc.vertical_rad);
        // Decoder: p = d * (cv cos, -cv sin, sv) + (ho sin, ho cos, vo).
        const Eigen::Vector3d dir(cv * h.x(), cv * h.y(), sv);
        const Eigen::Vector3d org(-lc.horizontal_offset_m * h.y(), lc.horizontal_offset_m * h.x(), lc.vertical_offset_m);
        Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
        T.linear() = q0.slerp(a, q1).toRotationMatrix();
        T.translation() = (1 - a) * T_w_l[b].translation() + a * T_w_l[b + 1].translation();
        Ray ray{T * org, (T.linear() * dir).normalized()};
        std::uint16_t units = 0;
        std::uint8_t refl = 0;
        if (const auto hit = world.castRay(ray, p_.max_range_m)) {
          const double d = hit->range_m + noise(rng) - lc.distance_correction_m;
          const bool lost = p_.dropout_probability > 0 && uni(rng) < p_.dropout_probability;
          if (!lost && d >= p_.min_range_m && d <= p_.max_range_m) {
            units = std::uint16_t(std::clamp(std::lround(d / 0.002), 1L, 65535L));
            // Reflectivity falls off mildly with range (calibrated VLP-16 values stay 0..100 for diffuse targets).
            refl = std::uint8_t(std::clamp(hit->reflectivity * (1.0 - 0.3 * hit->range_m / p_.max_range_m), 1.0, 255.0));
            ++returns;
          }
        }
        std::uint8_t* ret = blk + 4 + (f * kChannels + c) * 3;
        put16(ret, units);
        ret[2] = refl;
      }
  }
  // 4. Stamp: microseconds past the hour of the first firing; return mode and model.
  const double abs_us = std::fmod(epoch_s, 3600.0) * 1e6 + t_pkt_us;
  const auto us = std::uint32_t(std::llround(std::fmod(abs_us, 3600e6)));
  for (int i = 0; i < 4; ++i) pkt[1200 + i] = std::uint8_t(us >> (8 * i));
  pkt[1204] = 0x37;  // strongest return
  pkt[1205] = 0x22;  // VLP-16
  return pkt;
}

}  // namespace slamnav::sim3d
