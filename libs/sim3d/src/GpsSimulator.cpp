#include "slamnav/sim3d/GpsSimulator.h"

#include <cmath>
#include <cstdio>
#include <ctime>

namespace slamnav::sim3d {

namespace {
// User equivalent range error per GGA fix type, metres (typical receiver values).
double uere(int quality) {
  switch (quality) {
    case 2: return 0.7;
    case 4: return 0.02;
    case 5: return 0.3;
    default: return 2.5;
  }
}

std::string withChecksum(const std::string& body) {
  unsigned char x = 0;
  for (char c : body) x ^= static_cast<unsigned char>(c);
  char b[8];
  std::snprintf(b, sizeof b, "*%02X", x);
  return "$" + body + b;
}

// ddmm.mmmmmmm / dddmm.mmmmmmm and hemisphere.
std::string angle(double deg, bool lat) {
  const double a = std::abs(deg);
  const int d = int(a);
  const double m = (a - d) * 60;
  char b[40];
  std::snprintf(b, sizeof b, lat ? "%02d%010.7f,%c" : "%03d%010.7f,%c", d, m,
                lat ? (deg >= 0 ? 'N' : 'S') : (deg >= 0 ? 'E' : 'W'));
  return b;
}

std::tm utc(double unix_s, double& frac) {
  const auto whole = std::time_t(std::floor(unix_s));
  frac = unix_s - double(whole);
  std::tm tm{};
  gmtime_r(&whole, &tm);
  return tm;
}

std::string hhmmss(double unix_s) {
  double frac;
  const std::tm tm = utc(unix_s, frac);
  char b[16];
  std::snprintf(b, sizeof b, "%02d%02d%05.2f", tm.tm_hour, tm.tm_min, tm.tm_sec + std::min(frac, 0.994));
  return b;
}
}  // namespace

void GpsParams::validate() const {
  if (origin.size() != 3) throw config::InvalidParam("origin", "needs lat_deg lon_deg height_m");
  if (std::abs(origin[0]) > 89 || std::abs(origin[1]) > 180) throw config::InvalidParam("origin", "latitude or longitude out of range");
  if (antenna_on_base.size() != 3) throw config::InvalidParam("antenna_on_base", "needs x_m y_m z_m");
  if (fix_quality == 3) throw config::InvalidParam("fix_quality", "3 (PPS) is not a position fix type here");
}

std::string nmeaGga(double unix_s, const Geodetic& g, int quality, int satellites, double hdop) {
  char b[200];
  // Geoid separation 0: the altitude field is the ellipsoidal height.
  std::snprintf(b, sizeof b, "GPGGA,%s,%s,%s,%d,%02d,%.1f,%.3f,M,0.0,M,,", hhmmss(unix_s).c_str(),
                angle(g.lat_deg, true).c_str(), angle(g.lon_deg, false).c_str(), quality, satellites, hdop, g.height_m);
  return withChecksum(b);
}

std::string nmeaRmc(double unix_s, const Geodetic& g, double speed_mps, double course_deg) {
  double frac;
  const std::tm tm = utc(unix_s, frac);
  char b[200];
  std::snprintf(b, sizeof b, "GPRMC,%s,A,%s,%s,%.2f,%.1f,%02d%02d%02d,,,A", hhmmss(unix_s).c_str(),
                angle(g.lat_deg, true).c_str(), angle(g.lon_deg, false).c_str(), speed_mps / 0.514444, course_deg,
                tm.tm_mday, tm.tm_mon + 1, tm.tm_year % 100);
  return withChecksum(b);
}

GpsSimulator::GpsSimulator(const GpsParams& p, std::uint64_t seed)
    : p_(p), origin_{p.origin[0], p.origin[1], p.origin[2]}, rng_(seed) {}

GpsFix GpsSimulator::next(const Trajectory& traj, double epoch_s) {
  const double t = stampOf(k_++), dt = 1.0 / p_.rate_hz;
  Eigen::Isometry3d T_base_antenna = Eigen::Isometry3d::Identity();
  T_base_antenna.translation() = Eigen::Vector3d(p_.antenna_on_base.data());
  const Kinematics k = traj.kinematics(t, T_base_antenna);
  const Eigen::Vector3d sigma(p_.horizontal_sigma_m, p_.horizontal_sigma_m, p_.vertical_sigma_m);
  const Eigen::Vector3d n(n01_(rng_), n01_(rng_), n01_(rng_));
  if (p_.correlation_time_s > 0 && k_ > 1) {
    const double phi = std::exp(-dt / p_.correlation_time_s);
    error_ = phi * error_ + std::sqrt(1 - phi * phi) * sigma.cwiseProduct(n);
  } else {
    error_ = sigma.cwiseProduct(n);
  }
  GpsFix f;
  f.stamp_s = t;
  f.true_enu_m = k.T_world_frame.translation();
  f.measured_enu_m = f.true_enu_m + error_;
  if (u01_(rng_) < p_.outlier_probability) {
    const double dir = 2 * M_PI * u01_(rng_);
    f.measured_enu_m += p_.outlier_magnitude_m * Eigen::Vector3d(std::cos(dir), std::sin(dir), 0.5 * (2 * u01_(rng_) - 1));
    f.outlier = true;
  }
  f.hdop = std::clamp(p_.horizontal_sigma_m / uere(p_.fix_quality), 0.5, 20.0);
  const Geodetic g = enuToGeodetic(f.measured_enu_m, origin_);
  const double speed = k.v_world_mps.head<2>().norm();
  double course = std::atan2(k.v_world_mps.x(), k.v_world_mps.y()) * 180 / M_PI;  // from north, clockwise
  if (course < 0) course += 360;
  f.gga = nmeaGga(epoch_s + t, g, p_.fix_quality, p_.satellites, f.hdop);
  f.rmc = nmeaRmc(epoch_s + t, g, speed, speed > 0.1 ? course : 0.0);
  return f;
}

}  // namespace slamnav::sim3d
