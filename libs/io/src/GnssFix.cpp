#include "slamnav/io/GnssFix.h"

#include <mrpt/obs/CObservationGPS.h>
#include <mrpt/topography/conversions.h>

namespace slamnav::io {

using mrpt::obs::CObservationGPS;
namespace gnss = mrpt::obs::gnss;

std::optional<GnssFix> gnssFix(const Measurement& m) {
  const auto* g = dynamic_cast<const CObservationGPS*>(m.obs.get());
  if (!g) return std::nullopt;
  if (g->hasMsgClass<gnss::Message_NMEA_GGA>()) {
    const auto& f = g->getMsgByClass<gnss::Message_NMEA_GGA>().fields;
    if (f.fix_quality > 0) {
      GnssFix x;
      x.latitude_deg = f.latitude_degrees;
      x.longitude_deg = f.longitude_degrees;
      x.altitude_m = f.altitude_meters;
      x.has_altitude = true;
      x.fix_quality = f.fix_quality;
      x.hdop = f.thereis_HDOP ? f.HDOP : 0.0;
      x.satellites = static_cast<int>(f.satellitesUsed);
      x.message = "GGA";
      return x;
    }
  }
  if (g->hasMsgClass<gnss::Message_NMEA_RMC>()) {
    const auto& f = g->getMsgByClass<gnss::Message_NMEA_RMC>().fields;
    if (f.validity_char == 'A') {
      GnssFix x;
      x.latitude_deg = f.latitude_degrees;
      x.longitude_deg = f.longitude_degrees;
      x.fix_quality = 1;
      x.message = "RMC";
      return x;
    }
  }
  return std::nullopt;
}

Eigen::Vector3d geodeticToEnu(double lat_deg, double lon_deg, double alt_m, double lat0_deg, double lon0_deg,
                              double alt0_m) {
  mrpt::math::TPoint3D p;
  mrpt::topography::geodeticToENU_WGS84(mrpt::topography::TGeodeticCoords(lat_deg, lon_deg, alt_m), p,
                                        mrpt::topography::TGeodeticCoords(lat0_deg, lon0_deg, alt0_m));
  return {p.x, p.y, p.z};
}

Eigen::Vector3d LocalEnuFrame::toEnu(const GnssFix& fix) {
  if (!origin_) origin_ = fix;
  const double alt = fix.has_altitude && origin_->has_altitude ? fix.altitude_m : origin_->altitude_m;
  Eigen::Vector3d e = geodeticToEnu(fix.latitude_deg, fix.longitude_deg, alt, origin_->latitude_deg,
                                    origin_->longitude_deg, origin_->altitude_m);
  if (!(fix.has_altitude && origin_->has_altitude)) e.z() = 0;
  return e;
}

}  // namespace slamnav::io
