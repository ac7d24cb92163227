#include "slamnav/io/CarmenGeometry.h"

#include <cmath>
#include <cstdlib>

namespace slamnav::io {
namespace {

constexpr double kDeg = M_PI / 180.0;

std::optional<double> numericParam(const std::map<std::string, std::string>& params, const std::string& name) {
  const auto it = params.find(name);
  if (it == params.end()) return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(it->second.c_str(), &end);
  if (end == it->second.c_str() || !std::isfinite(v)) return std::nullopt;
  return v;
}

/// "front" for FLASER/ROBOTLASER1/RAWLASER1, "rear" for RLASER/RAWLASER2: the CARMEN parameter prefix
/// (laser 1 is the front laser, laser 2 the rear one); RAWLASER3/4 have no mount parameters.
std::string side(const CarmenLaser& laser) {
  if (laser.type == "RLASER" || laser.type == "RAWLASER2") return "rear";
  if (laser.type == "RAWLASER3" || laser.type == "RAWLASER4") return "none";
  return "front";
}

double resolutionRad(const CarmenLaser& laser, const CarmenParams& params,
                     const std::map<std::string, std::string>& log_params) {
  if (params.resolution_deg > 0) return params.resolution_deg * kDeg;
  if (laser.resolution_rad) return *laser.resolution_rad;
  if (auto r = numericParam(log_params, "laser_" + side(laser) + "_laser_resolution"); r && *r > 0)
    return *r * kDeg;
  return carmenGuessResolutionRad(laser.ranges.size());
}

double maxRangeM(const CarmenLaser& laser, const CarmenParams& params,
                 const std::map<std::string, std::string>& log_params) {
  if (params.max_range_m > 0) return params.max_range_m;
  if (laser.max_range_m && *laser.max_range_m > 0) return *laser.max_range_m;
  if (auto r = numericParam(log_params, "robot_" + side(laser) + "_laser_max"); r && *r > 0) return *r;
  return 80.0;
}

common::Pose2 mount(const CarmenLaser& laser, const std::map<std::string, std::string>& log_params) {
  const std::string s = side(laser);
  const double x = numericParam(log_params, "robot_" + s + "laser_offset").value_or(0.0);
  const double y = numericParam(log_params, "robot_" + s + "laser_side_offset").value_or(0.0);
  const double yaw = numericParam(log_params, "robot_" + s + "laser_angular_offset").value_or(0.0);
  return {x, y, yaw + (s == "rear" ? M_PI : 0.0)};
}

}  // namespace

double carmenGuessResolutionRad(std::size_t beams) {
  if (beams == 180 || beams == 181) return 1.0 * kDeg;
  if (beams == 360 || beams == 361) return 0.5 * kDeg;
  if (beams == 400 || beams == 401) return 0.25 * kDeg;
  return beams > 1 ? M_PI / static_cast<double>(beams - 1) : M_PI;
}

CarmenScanGeometry carmenScanGeometry(const CarmenLaser& laser, const CarmenParams& params,
                                      const std::map<std::string, std::string>& log_params) {
  CarmenScanGeometry g;
  g.resolution_rad = resolutionRad(laser, params, log_params);
  g.start_angle_rad = laser.start_angle_rad ? *laser.start_angle_rad : params.start_angle_deg * kDeg;
  const std::size_t n = laser.ranges.size();
  g.aperture_rad = n > 1 ? static_cast<double>(n - 1) * g.resolution_rad : 0.0;
  g.max_range_m = maxRangeM(laser, params, log_params);
  g.T_base_laser = mount(laser, log_params);
  g.T_base_scan = g.T_base_laser * common::Pose2(0, 0, g.start_angle_rad + 0.5 * g.aperture_rad);
  return g;
}

}  // namespace slamnav::io
