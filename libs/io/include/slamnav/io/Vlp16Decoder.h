// Our own Velodyne VLP-16 decoder: the 1206-byte UDP data packets (as stored
// in CObservationVelodyneScan::scan_packets) plus the per-laser calibration to
// points with ring, azimuth and the exact firing time of every return.
//
// Packet (VLP-16 user manual, 63-9243 rev. D, §9): 12 blocks of 100 bytes
// (flag FF EE, azimuth uint16 LE in 0.01 deg, 32 returns of distance uint16 LE
// in 2 mm units + reflectivity) = 2 firing sequences x 16 channels per block,
// then a uint32 LE stamp (microseconds past the hour of the first firing of the
// first block), the return mode (0x37 strongest, 0x38 last, 0x39 dual) and the
// product id (0x22 VLP-16, 0x24 Puck Hi-Res, same timing).
// Timing (manual §9.5): channel c of firing sequence f of block b fires at
//   t = b * 110.592 + f * 55.296 + c * 2.304 us after the packet stamp
// (dual return: blocks 2k and 2k+1 are the same firing, t uses k).
// Azimuth of that channel (manual §9.6, "precision azimuth"): the block's
// azimuth + its step to the next block (the previous step for the last block)
// x (f * 55.296 + c * 2.304) / 110.592.
// Point (MRPT's sensor frame: x at azimuth 0, azimuth turning clockwise seen
// from above, i.e. y = -sin): with d = distance + distance correction, the
// vertical angle w and the offsets of the laser,
//   x = d cos w cos a + h sin a,  y = -(d cos w sin a - h cos a),  z = d sin w + v.
// Every one of the 32 returns of a block is decoded: MRPT 2.5.8's own decoder
// reads only the first firing sequence (16 of 32) and stamps points with the
// packet time.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace slamnav::io {

inline constexpr std::size_t kVlp16PacketBytes = 1206;
inline constexpr std::uint8_t kVlp16ProductId = 0x22;
inline constexpr std::uint8_t kPuckHiResProductId = 0x24;

/// One laser (channel) of the sensor.
struct Vlp16Laser {
  double vertical_rad = 0;
  double vertical_offset_m = 0;    ///< v: added to z
  double horizontal_offset_m = 0;  ///< h: sideways offset of the laser
  double distance_correction_m = 0;
  double azimuth_correction_rad = 0;  ///< added to the azimuth (0 for a VLP-16)
};

/// The 16 lasers of the VLP-16 datasheet / manual table 9-1 (channel order:
/// -15, 1, -13, 3, ... 15 deg; vertical offsets 11.2 .. -11.2 mm).
std::vector<Vlp16Laser> vlp16DatasheetCalibration();

struct Vlp16DecodeParams {
  double min_range_m = 1.0;    ///< shorter returns are dropped (VLP-16: 1 m blind zone)
  double max_range_m = 130.0;  ///< longer returns are dropped
};

/// Decoded sweep: one column per kept return, in packet / block / firing / channel order.
struct Vlp16Points {
  Eigen::Matrix3Xf xyz;             ///< sensor frame
  std::vector<float> time_s;        ///< firing time relative to the first packet's stamp (first firing)
  std::vector<std::uint8_t> ring;   ///< laser id 0..15 (channel, as in the calibration)
  std::vector<float> intensity;     ///< calibrated reflectivity 0..255
  std::vector<float> azimuth_rad;   ///< corrected azimuth of the firing, [0, 2 pi), clockwise
  std::size_t packets = 0;
  std::size_t dual_return_packets = 0;  ///< packets in dual-return mode (both returns kept, duplicates once)
  std::size_t returns_in_packets = 0;   ///< non-zero distances seen (before the range filter)
};

/// A packet that is not a valid VLP-16 data packet: which one and why.
class Vlp16FormatError : public std::runtime_error {
 public:
  Vlp16FormatError(std::size_t packet, const std::string& problem)
      : std::runtime_error("VLP-16 packet " + std::to_string(packet) + ": " + problem), packet_(packet) {}
  std::size_t packet() const { return packet_; }

 private:
  std::size_t packet_;
};

/// Product id of a packet (byte 1205).
inline std::uint8_t velodyneProductId(const std::uint8_t* packet) { return packet[1205]; }

/// Decodes `n_packets` consecutive packets of kVlp16PacketBytes bytes each.
/// `calib` needs 16 lasers. Throws Vlp16FormatError on a block without the FF EE
/// flag, an azimuth >= 36000, an unknown return mode, a product id other than
/// VLP-16 / Puck Hi-Res, or packet stamps that go back or jump by more than 1 s
/// (hour roll-over is handled); std::invalid_argument on a bad calibration.
Vlp16Points decodeVlp16(const std::uint8_t* packets, std::size_t n_packets, const std::vector<Vlp16Laser>& calib,
                        const Vlp16DecodeParams& p = {});

/// Indices of the points of every other firing sequence (parity 0: the 1st, 3rd, ... firing;
/// 1: the 2nd, 4th, ...), given the rings of a decoded sweep in decode order: a new firing
/// starts where the ring number does not increase. The two halves sample the same surfaces
/// interleaved (a real-geometry registration pair from one sweep).
std::vector<int> vlp16FiringHalf(const std::vector<std::uint8_t>& ring, int parity);

/// Non-zero returns in the packets (no decoding): what the sweep can give at most.
std::size_t vlp16ReturnCount(const std::uint8_t* packets, std::size_t n_packets);

}  // namespace slamnav::io
