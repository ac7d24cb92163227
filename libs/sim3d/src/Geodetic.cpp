#include "slamnav/sim3d/Geodetic.h"

#include <Eigen/Geometry>
#include <cmath>

namespace slamnav::sim3d {

namespace {
// WGS84 (NIMA TR8350.2).
constexpr double kA = 6378137.0, kF = 1 / 298.257223563, kE2 = kF * (2 - kF);
constexpr double kDeg = M_PI / 180;

Eigen::Vector3d toEcef(const Geodetic& g) {
  const double lat = g.lat_deg * kDeg, lon = g.lon_deg * kDeg;
  const double n = kA / std::sqrt(1 - kE2 * std::sin(lat) * std::sin(lat));
  return {(n + g.height_m) * std::cos(lat) * std::cos(lon), (n + g.height_m) * std::cos(lat) * std::sin(lon),
          (n * (1 - kE2) + g.height_m) * std::sin(lat)};
}

// Rows: east, north, up at the origin.
Eigen::Matrix3d enuRotation(const Geodetic& o) {
  const double lat = o.lat_deg * kDeg, lon = o.lon_deg * kDeg;
  Eigen::Matrix3d R;
  R << -std::sin(lon), std::cos(lon), 0,                                            //
      -std::sin(lat) * std::cos(lon), -std::sin(lat) * std::sin(lon), std::cos(lat),  //
      std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat);
  return R;
}

// Iterative inverse (converges to < 1e-12 rad in a handful of steps near the surface).
Geodetic fromEcef(const Eigen::Vector3d& x) {
  const double lon = std::atan2(x.y(), x.x()), p = std::hypot(x.x(), x.y());
  double lat = std::atan2(x.z(), p * (1 - kE2)), h = 0;
  for (int i = 0; i < 10; ++i) {
    const double n = kA / std::sqrt(1 - kE2 * std::sin(lat) * std::sin(lat));
    h = p / std::cos(lat) - n;
    lat = std::atan2(x.z(), p * (1 - kE2 * n / (n + h)));
  }
  return {lat / kDeg, lon / kDeg, h};
}
}  // namespace

Geodetic enuToGeodetic(const Eigen::Vector3d& enu_m, const Geodetic& origin) {
  return fromEcef(toEcef(origin) + enuRotation(origin).transpose() * enu_m);
}

Eigen::Vector3d geodeticToEnu(const Geodetic& g, const Geodetic& origin) {
  return enuRotation(origin) * (toEcef(g) - toEcef(origin));
}

}  // namespace slamnav::sim3d
