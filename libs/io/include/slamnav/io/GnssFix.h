// GNSS fixes from CObservationGPS (NMEA GGA preferred, RMC as fallback) and
// their position in a local East-North-Up frame about the first fix (WGS84).
// Values only: no MRPT types leave this header.
//
//   LocalEnuFrame enu;
//   if (auto fix = gnssFix(m)) { Eigen::Vector3d p = enu.toEnu(*fix); ... }
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>

#include "slamnav/io/Measurement.h"

namespace slamnav::io {

struct GnssFix {
  double latitude_deg = 0, longitude_deg = 0;
  double altitude_m = 0;      ///< ellipsoidal (GGA altitude); RMC has none
  bool has_altitude = false;  ///< false for RMC: the vertical is unknown
  int fix_quality = 0;        ///< NMEA GGA quality (1 GPS, 2 DGPS, 4 RTK fixed, 5 RTK float); RMC: 1
  double hdop = 0;            ///< 0: not given
  int satellites = 0;
  std::string message;        ///< "GGA" or "RMC"
};

/// The fix of a Gnss measurement: GGA when present and valid (quality > 0),
/// else RMC with validity 'A'; nullopt when there is neither (or the
/// measurement is not a CObservationGPS).
std::optional<GnssFix> gnssFix(const Measurement& m);

/// Local ENU frame anchored at the first fix it converts.
class LocalEnuFrame {
 public:
  /// ENU of `fix` (m). The first call sets the origin (its ENU is 0); a fix
  /// without altitude is placed at the origin's altitude.
  Eigen::Vector3d toEnu(const GnssFix& fix);
  bool hasOrigin() const { return origin_.has_value(); }
  const std::optional<GnssFix>& origin() const { return origin_; }

 private:
  std::optional<GnssFix> origin_;
};

/// ENU (m) of a geodetic point about a geodetic origin, WGS84.
Eigen::Vector3d geodeticToEnu(double lat_deg, double lon_deg, double alt_m, double lat0_deg, double lon0_deg,
                              double alt0_m);

}  // namespace slamnav::io
