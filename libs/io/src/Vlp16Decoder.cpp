#include "slamnav/io/Vlp16Decoder.h"

#include <cmath>

namespace slamnav::io {

namespace {
constexpr int kBlocks = 12, kChannels = 16, kRotationUnits = 36000;
constexpr double kBlockPeriod_us = 110.592, kFiringPeriod_us = 55.296, kChannelPeriod_us = 2.304;
constexpr double kDistanceUnit_m = 0.002;
constexpr std::uint8_t kStrongest = 0x37, kLast = 0x38, kDual = 0x39;

std::string hex(unsigned v) {
  static const char* d = "0123456789ABCDEF";
  return std::string("0x") + d[(v >> 4) & 15] + d[v & 15];
}

std::uint16_t get16(const std::uint8_t* p) { return std::uint16_t(p[0] | (p[1] << 8)); }
std::uint32_t get32(const std::uint8_t* p) {
  return std::uint32_t(p[0]) | (std::uint32_t(p[1]) << 8) | (std::uint32_t(p[2]) << 16) | (std::uint32_t(p[3]) << 24);
}

struct LaserTrig {
  float cos_v, sin_v, v, h, dcorr;
  double az_corr;
};
}  // namespace

std::vector<Vlp16Laser> vlp16DatasheetCalibration() {
  static const double kVertDeg[16] = {-15, 1, -13, 3, -11, 5, -9, 7, -7, 9, -5, 11, -3, 13, -1, 15};
  static const double kVertOffsetMm[16] = {11.2, -0.7, 9.7, -2.2, 8.1, -3.7, 6.6, -5.1,
                                           5.1,  -6.6, 3.7, -8.1, 2.2, -9.7, 0.7, -11.2};
  std::vector<Vlp16Laser> out(16);
  for (int i = 0; i < 16; ++i) {
    out[std::size_t(i)].vertical_rad = kVertDeg[i] * M_PI / 180.0;
    out[std::size_t(i)].vertical_offset_m = kVertOffsetMm[i] * 1e-3;
  }
  return out;
}

std::size_t vlp16ReturnCount(const std::uint8_t* packets, std::size_t n) {
  std::size_t count = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint8_t* pkt = packets + k * kVlp16PacketBytes;
    for (int b = 0; b < kBlocks; ++b)
      for (int r = 0; r < 2 * kChannels; ++r) count += get16(pkt + b * 100 + 4 + 3 * r) != 0;
  }
  return count;
}

Vlp16Points decodeVlp16(const std::uint8_t* packets, std::size_t n, const std::vector<Vlp16Laser>& calib,
                        const Vlp16DecodeParams& p) {
  if (calib.size() != std::size_t(kChannels))
    throw std::invalid_argument("decodeVlp16: the calibration has " + std::to_string(calib.size()) +
                                " lasers, a VLP-16 needs 16");
  LaserTrig L[kChannels];
  for (int c = 0; c < kChannels; ++c) {
    const Vlp16Laser& l = calib[std::size_t(c)];
    L[c] = {float(std::cos(l.vertical_rad)), float(std::sin(l.vertical_rad)), float(l.vertical_offset_m),
            float(l.horizontal_offset_m), float(l.distance_correction_m), l.azimuth_correction_rad};
  }
  Vlp16Points out;
  out.packets = n;
  const std::size_t cap = n * kBlocks * 2 * kChannels;
  out.xyz.resize(3, Eigen::Index(cap));
  out.time_s.reserve(cap);
  out.ring.reserve(cap);
  out.intensity.reserve(cap);
  out.azimuth_rad.reserve(cap);
  Eigen::Index m = 0;
  const double min_d = p.min_range_m, max_d = p.max_range_m;
  const double unit_rad = 2 * M_PI / kRotationUnits;
  std::uint32_t prev_us = 0;
  double t_pkt_s = 0;  // stamp of the current packet relative to the first one
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint8_t* pkt = packets + k * kVlp16PacketBytes;
    const std::uint8_t mode = pkt[1204], product = pkt[1205];
    if (product != kVlp16ProductId && product != kPuckHiResProductId)
      throw Vlp16FormatError(k, "product id " + hex(product) + " is not a VLP-16 (0x22) or Puck Hi-Res (0x24)");
    if (mode != kStrongest && mode != kLast && mode != kDual)
      throw Vlp16FormatError(k, "unknown return mode " + hex(mode) + " (0x37 strongest, 0x38 last, 0x39 dual)");
    const std::uint32_t us = get32(pkt + 1200);
    if (us >= 3600u * 1000000u) throw Vlp16FormatError(k, "stamp " + std::to_string(us) + " us is past the hour");
    if (k == 0) {
      prev_us = us;
    } else {
      // Microseconds past the hour: one roll-over is a forward step.
      const std::int64_t step = (std::int64_t(us) - std::int64_t(prev_us) + 3600000000LL) % 3600000000LL;
      if (step > 1000000)
        throw Vlp16FormatError(k, "stamp " + std::to_string(us) + " us goes back or jumps by more than 1 s after " +
                                      std::to_string(prev_us) + " us");
      t_pkt_s += double(step) * 1e-6;
      prev_us = us;
    }
    const bool dual = mode == kDual;
    out.dual_return_packets += dual;
    int az[kBlocks];
    for (int b = 0; b < kBlocks; ++b) {
      const std::uint8_t* blk = pkt + b * 100;
      if (blk[0] != 0xFF || blk[1] != 0xEE)
        throw Vlp16FormatError(k, "block " + std::to_string(b) + " has flag " + hex(blk[0]) + " " + hex(blk[1]) +
                                      ", not FF EE (upper bank)");
      az[b] = get16(blk + 2);
      if (az[b] >= kRotationUnits)
        throw Vlp16FormatError(k, "block " + std::to_string(b) + " azimuth " + std::to_string(az[b]) + " >= 36000");
    }
    // Dual return: blocks (2j, 2j+1) are one firing, the step is to block 2j+2.
    const int stride = dual ? 2 : 1;
    for (int b = 0; b < kBlocks; ++b) {
      const int fire = dual ? b / 2 : b;  // firing block index (timing)
      const int first_of = fire * stride;
      int step;
      if (first_of + stride < kBlocks)
        step = (az[first_of + stride] - az[first_of] + kRotationUnits) % kRotationUnits;
      else
        step = (az[first_of] - az[first_of - stride] + kRotationUnits) % kRotationUnits;
      const std::uint8_t* blk = pkt + b * 100;
      const std::uint8_t* twin = dual && (b % 2 == 1) ? pkt + (b - 1) * 100 : nullptr;
      for (int f = 0; f < 2; ++f)
        for (int c = 0; c < kChannels; ++c) {
          const std::uint8_t* ret = blk + 4 + 3 * (f * kChannels + c);
          const std::uint16_t units = get16(ret);
          if (units == 0) continue;
          ++out.returns_in_packets;
          // Dual mode: the second block repeats the first when both returns are the same.
          if (twin && get16(twin + 4 + 3 * (f * kChannels + c)) == units) continue;
          const LaserTrig& l = L[c];
          const float d = float(units * kDistanceUnit_m) + l.dcorr;
          if (d < min_d || d > max_d) continue;
          const double dt_us = f * kFiringPeriod_us + c * kChannelPeriod_us;
          double a = (az[first_of] + step * dt_us / kBlockPeriod_us) * unit_rad + l.az_corr;
          a = std::fmod(a, 2 * M_PI);
          if (a < 0) a += 2 * M_PI;
          const float ca = float(std::cos(a)), sa = float(std::sin(a));
          const float xy = d * l.cos_v;
          out.xyz.col(m++) = Eigen::Vector3f(xy * ca + l.h * sa, -(xy * sa - l.h * ca), d * l.sin_v + l.v);
          out.time_s.push_back(float(t_pkt_s + (fire * kBlockPeriod_us + dt_us) * 1e-6));
          out.ring.push_back(std::uint8_t(c));
          out.intensity.push_back(float(ret[2]));
          out.azimuth_rad.push_back(float(a));
        }
    }
  }
  out.xyz.conservativeResize(3, m);
  return out;
}

std::vector<int> vlp16FiringHalf(const std::vector<std::uint8_t>& ring, int parity) {
  std::vector<int> keep;
  keep.reserve(ring.size() / 2 + 1);
  int firing = 0;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    if (i > 0 && ring[i] <= ring[i - 1]) ++firing;
    if (firing % 2 == parity) keep.push_back(int(i));
  }
  return keep;
}

}  // namespace slamnav::io
