// A Velodyne VLP-16 that writes real data packets (the 1206-byte UDP payload:
// 12 blocks of flag 0xFFEE, azimuth in 0.01 deg and 2 firing sequences x 16
// channels of (distance in 2 mm, reflectivity), a 4-byte microsecond-past-the-
// hour stamp, return mode 0x37 and model 0x22). Timing follows the VLP-16
// manual: a firing sequence every 55.296 us, channels 2.304 us apart. Every
// ray is cast at its own firing time from the moving sensor, so the sweep
// carries true motion distortion. Ray directions are exactly those a decoder
// reconstructs from the packet with the manual's azimuth interpolation (libs/io
// Vlp16Decoder.h), so decoded points lie on the world surfaces up to noise.
// (MRPT 2.5.8's decoder is off by up to 0.01 deg: its sin/cos table steps by
// 2 pi / 35999, and it reads only the first firing of each block.)
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "slamnav/config/Field.h"
#include "slamnav/sim3d/Trajectory.h"
#include "slamnav/sim3d/World.h"

namespace slamnav::sim3d {

/// The [lidar] section.
struct LidarParams {
  bool enabled = true;
  std::string label = "VLP16";
  double rate_hz = 10;
  double max_range_m = 100;
  double min_range_m = 1.0;
  double range_noise_m = 0.03;       ///< one sigma (the VLP-16 datasheet says +/- 3 cm)
  double dropout_probability = 0.0;  ///< returns lost at random
  std::vector<double> pose_on_base = {0, 0, 1.8, 0, 0, 0};  ///< x y z (m) roll pitch yaw (deg)

  template <class V>
  void visit(V& v) {
    v.field("enabled", enabled, "simulate the lidar");
    v.field("label", label, "sensorLabel of the observations");
    v.field("rate_hz", rate_hz, "rotation rate (VLP-16: 5..20 Hz)", config::between(5, 20));
    v.field("max_range_m", max_range_m, "longest return (VLP-16: 100 m)", config::between(1, 130));
    v.field("min_range_m", min_range_m, "shortest return kept by the decoder", config::between(0.1, 10));
    v.field("range_noise_m", range_noise_m, "one-sigma range noise", config::between(0, 1));
    v.field("dropout_probability", dropout_probability, "probability that a return is lost", config::between(0, 1));
    v.field("pose_on_base", pose_on_base, "sensor pose on the base: x_m y_m z_m roll_deg pitch_deg yaw_deg");
  }
  void validate() const;
};

using Vlp16Packet = std::array<std::uint8_t, 1206>;

/// One 360-degree sweep: consecutive packets, the first one starting at stamp_s.
struct Vlp16Sweep {
  double stamp_s = 0;  ///< firing time of the first channel of the first packet (seconds since the start)
  std::vector<Vlp16Packet> packets;
  std::size_t returns = 0;  ///< non-zero distances written
};

/// The VLP-16 laser geometry as MRPT's built-in calibration gives it.
struct LaserCalib {
  double vertical_rad = 0, distance_correction_m = 0, vertical_offset_m = 0, horizontal_offset_m = 0;
};
std::vector<LaserCalib> vlp16Calibration();

class Vlp16Simulator {
 public:
  Vlp16Simulator(const LidarParams& p, std::uint64_t seed);

  /// Packets whose start time falls in [n / rate, (n + 1) / rate) seconds since the start.
  Vlp16Sweep sweep(std::size_t n, const World& world, const Trajectory& traj, double epoch_s) const;

  static constexpr double kFiringPeriod_us = 55.296;
  static constexpr double kChannelPeriod_us = 2.304;
  static constexpr double kBlockPeriod_us = 2 * kFiringPeriod_us;
  static constexpr double kPacketPeriod_us = 12 * kBlockPeriod_us;

 private:
  Vlp16Packet packet(std::size_t k, const World& world, const Trajectory& traj, double epoch_s,
                     std::size_t& returns) const;

  LidarParams p_;
  Eigen::Isometry3d T_base_lidar_;
  std::vector<LaserCalib> calib_;
  std::uint64_t seed_;
};

}  // namespace slamnav::sim3d
