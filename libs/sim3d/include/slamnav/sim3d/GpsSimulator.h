// A GNSS receiver on the vehicle: fixes of the antenna (lever arm on the base)
// at 1..10 Hz with horizontal/vertical noise (white, or first-order
// Gauss-Markov with a correlation time), occasional outliers (multipath jumps
// the receiver does not flag), reported as NMEA GGA and RMC sentences about a
// geodetic origin. HDOP is the horizontal sigma over the UERE of the fix type.
#pragma once

#include <random>
#include <string>
#include <vector>

#include "slamnav/config/Field.h"
#include "slamnav/sim3d/Geodetic.h"
#include "slamnav/sim3d/Trajectory.h"

namespace slamnav::sim3d {

/// The [gps] section.
struct GpsParams {
  bool enabled = false;
  std::string label = "GPS";
  double rate_hz = 5;
  std::vector<double> origin = {32.0603, 118.7969, 10.0};  ///< lat_deg lon_deg ellipsoidal height_m of world (0,0,0)
  double horizontal_sigma_m = 1.5;
  double vertical_sigma_m = 3.0;
  double correlation_time_s = 0;  ///< 0: white noise
  double outlier_probability = 0.01;
  double outlier_magnitude_m = 15;
  int fix_quality = 1;  ///< GGA quality: 1 GPS, 2 DGPS, 4 RTK fixed, 5 RTK float
  int satellites = 10;
  std::vector<double> antenna_on_base = {0, 0, 1.9};  ///< x y z (m)

  template <class V>
  void visit(V& v) {
    v.field("enabled", enabled, "simulate the GNSS receiver");
    v.field("label", label, "sensorLabel of the observations");
    v.field("rate_hz", rate_hz, "fix rate", config::between(1, 10));
    v.field("origin", origin, "geodetic origin of the world frame: lat_deg lon_deg height_m (WGS84 ellipsoid)");
    v.field("horizontal_sigma_m", horizontal_sigma_m, "one-sigma noise per horizontal axis", config::nonNegative());
    v.field("vertical_sigma_m", vertical_sigma_m, "one-sigma vertical noise", config::nonNegative());
    v.field("correlation_time_s", correlation_time_s, "Gauss-Markov correlation time of the noise (0: white)",
            config::nonNegative());
    v.field("outlier_probability", outlier_probability, "probability that a fix is an outlier", config::between(0, 1));
    v.field("outlier_magnitude_m", outlier_magnitude_m, "horizontal size of an outlier jump", config::nonNegative());
    v.field("fix_quality", fix_quality, "GGA fix quality: 1 GPS, 2 DGPS, 4 RTK fixed, 5 RTK float",
            config::between(1, 5));
    v.field("satellites", satellites, "satellites in use (GGA)", config::between(4, 40));
    v.field("antenna_on_base", antenna_on_base, "antenna position on the base: x_m y_m z_m");
  }
  void validate() const;
};

struct GpsFix {
  double stamp_s = 0;              ///< seconds since the start
  Eigen::Vector3d true_enu_m;      ///< antenna position, world = ENU
  Eigen::Vector3d measured_enu_m;  ///< with noise (and outlier)
  bool outlier = false;
  double hdop = 1;
  std::string gga, rmc;            ///< NMEA sentences with checksums and CRLF-free
};

class GpsSimulator {
 public:
  GpsSimulator(const GpsParams& p, std::uint64_t seed);
  /// The next fix (index 0 at t = 0); epoch_s is the UNIX time of t = 0 (for the UTC fields).
  GpsFix next(const Trajectory& traj, double epoch_s);
  double stampOf(std::size_t k) const { return double(k) / p_.rate_hz; }
  std::size_t index() const { return k_; }

 private:
  GpsParams p_;
  Geodetic origin_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> n01_{0.0, 1.0};
  std::uniform_real_distribution<double> u01_{0.0, 1.0};
  Eigen::Vector3d error_ = Eigen::Vector3d::Zero();
  std::size_t k_ = 0;
};

/// "$GPGGA,...*hh" for a fix (UTC from unix_s).
std::string nmeaGga(double unix_s, const Geodetic& g, int quality, int satellites, double hdop);
/// "$GPRMC,...*hh" with speed over ground and course.
std::string nmeaRmc(double unix_s, const Geodetic& g, double speed_mps, double course_deg);

}  // namespace slamnav::sim3d
