// WGS84 geodetic <-> local ENU (east, north, up) about an origin; the tests check
// it against MRPT's geodeticToENU_WGS84, which the GPS consumers use.
#pragma once

#include <Eigen/Core>

namespace slamnav::sim3d {

struct Geodetic {
  double lat_deg = 0, lon_deg = 0, height_m = 0;  ///< height above the ellipsoid
};

Geodetic enuToGeodetic(const Eigen::Vector3d& enu_m, const Geodetic& origin);
Eigen::Vector3d geodeticToEnu(const Geodetic& g, const Geodetic& origin);

}  // namespace slamnav::sim3d
