// Field-by-field CARMEN line parsing with a cursor over the line's characters.
#include "slamnav/io/CarmenParser.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>

namespace slamnav::io {
namespace {

constexpr long kMaxBeams = 100000;

class Cursor {
 public:
  Cursor(const std::string& line, std::string type) : p_(line.c_str()), type_(std::move(type)) {}

  bool atEnd() {
    skipSpace();
    return *p_ == '\0';
  }
  double number(const char* what) {
    skipSpace();
    if (*p_ == '\0') fail(std::string("missing ") + what);
    char* end = nullptr;
    const double v = std::strtod(p_, &end);
    if (end == p_ || (*end != '\0' && !std::isspace(static_cast<unsigned char>(*end))))
      fail(std::string("expected a number for ") + what + ", got '" + word() + "'");
    p_ = end;
    return v;
  }
  long integer(const char* what, long lo, long hi) {
    skipSpace();
    if (*p_ == '\0') fail(std::string("missing ") + what);
    char* end = nullptr;
    const long v = std::strtol(p_, &end, 10);
    if (end == p_ || (*end != '\0' && !std::isspace(static_cast<unsigned char>(*end))))
      fail(std::string("expected an integer for ") + what + ", got '" + word() + "'");
    if (v < lo || v > hi)
      fail(std::string(what) + " = " + std::to_string(v) + " out of range [" + std::to_string(lo) + ", " +
           std::to_string(hi) + "]");
    p_ = end;
    return v;
  }
  /// Finite number (poses and stamps must be).
  double finite(const char* what) {
    const double v = number(what);
    if (!std::isfinite(v)) fail(std::string(what) + " is not finite");
    return v;
  }
  std::string word() {
    skipSpace();
    const char* b = p_;
    while (*p_ != '\0' && !std::isspace(static_cast<unsigned char>(*p_))) ++p_;
    return std::string(b, p_);
  }
  std::vector<float> ranges(long n) {
    std::vector<float> r(static_cast<std::size_t>(n));
    for (long i = 0; i < n; ++i) {
      skipSpace();
      if (*p_ == '\0')
        fail("expected " + std::to_string(n) + " range readings, found " + std::to_string(i));
      r[static_cast<std::size_t>(i)] = static_cast<float>(number("range reading"));
    }
    return r;
  }
  common::Pose2 pose(const char* what) {
    const double x = finite(what), y = finite(what), th = finite(what);
    return {x, y, th};
  }
  [[noreturn]] void fail(const std::string& problem) const { throw CarmenSyntaxError(type_ + ": " + problem); }

 private:
  void skipSpace() {
    while (*p_ != '\0' && std::isspace(static_cast<unsigned char>(*p_))) ++p_;
  }
  const char* p_;
  std::string type_;
};

/// ipc_timestamp [hostname logger_timestamp]: the trailer every message carries.
template <class Msg>
void readTrailer(Cursor& c, Msg& m) {
  m.stamp_s = c.finite("ipc_timestamp");
  if (c.atEnd()) return;
  m.host = c.word();
  if (!c.atEnd()) m.logger_stamp_s = c.finite("logger_timestamp");
}

CarmenLaser parseOldLaser(Cursor& c, const std::string& type) {
  CarmenLaser l;
  l.type = type;
  const long n = c.integer("num_readings", 1, kMaxBeams);
  l.ranges = c.ranges(n);
  l.laser_pose = c.pose("laser pose");
  l.robot_pose = c.pose("odometry pose");
  readTrailer(c, l);
  return l;
}

/// laser_type start_angle fov angular_resolution maximum_range accuracy remission_mode
/// num_readings [ranges] num_remissions [remissions]: the head of ROBOTLASER1 and RAWLASERn.
void parseLaserConfigAndRanges(Cursor& c, CarmenLaser& l) {
  c.integer("laser_type", -1000, 1000);
  l.start_angle_rad = c.finite("start_angle");
  l.fov_rad = c.finite("field_of_view");
  l.resolution_rad = c.finite("angular_resolution");
  l.max_range_m = c.finite("maximum_range");
  c.number("accuracy");
  c.integer("remission_mode", -1000, 1000);
  const long n = c.integer("num_readings", 1, kMaxBeams);
  l.ranges = c.ranges(n);
  const long nr = c.integer("num_remissions", 0, kMaxBeams);
  for (long i = 0; i < nr; ++i) c.number("remission");
  if (!(*l.resolution_rad > 0)) c.fail("angular_resolution must be > 0");
}

CarmenLaser parseRobotLaser(Cursor& c) {
  CarmenLaser l;
  l.type = "ROBOTLASER1";
  parseLaserConfigAndRanges(c, l);
  l.laser_pose = c.pose("laser pose");
  l.robot_pose = c.pose("robot pose");
  for (const char* f : {"tv", "rv", "forward_safety_dist", "side_safety_dist", "turn_axis"}) c.number(f);
  readTrailer(c, l);
  return l;
}

/// RAWLASER1..4: the laser alone, no poses.
CarmenLaser parseRawLaser(Cursor& c, const std::string& type) {
  CarmenLaser l;
  l.type = type;
  l.has_poses = false;
  parseLaserConfigAndRanges(c, l);
  readTrailer(c, l);
  return l;
}

CarmenOdom parseOdom(Cursor& c) {
  CarmenOdom o;
  o.pose = c.pose("odometry pose");
  o.tv_mps = c.finite("tv");
  o.rv_radps = c.finite("rv");
  o.accel_mps2 = c.finite("accel");
  readTrailer(c, o);
  return o;
}

CarmenImu parseImu(Cursor& c) {
  CarmenImu m;
  for (double& a : m.acc_mps2) a = c.finite("acceleration");
  for (double& q : m.quat_wxyz) q = c.finite("quaternion");
  for (double& b : m.mag) b = c.finite("magnetometer");
  for (double& w : m.gyro_radps) w = c.finite("gyro");
  readTrailer(c, m);
  return m;
}

}  // namespace

CarmenLine parseCarmenLine(const std::string& line) {
  std::size_t b = 0;
  while (b < line.size() && std::isspace(static_cast<unsigned char>(line[b]))) ++b;
  if (b == line.size() || line[b] == '#') return CarmenBlank{};
  std::size_t e = b;
  while (e < line.size() && !std::isspace(static_cast<unsigned char>(line[e]))) ++e;
  const std::string type = line.substr(b, e - b);
  const bool raw_laser = type.size() == 9 && type.compare(0, 8, "RAWLASER") == 0 && type[8] >= '1' && type[8] <= '4';
  const bool known = type == "FLASER" || type == "RLASER" || type == "ROBOTLASER1" || raw_laser || type == "ODOM" ||
                     type == "IMU" || type == "PARAM";
  if (!known) return CarmenUnknown{type};
  Cursor c(line, type);
  c.word();  // the type itself
  if (type == "FLASER" || type == "RLASER") return parseOldLaser(c, type);
  if (type == "ROBOTLASER1") return parseRobotLaser(c);
  if (raw_laser) return parseRawLaser(c, type);
  if (type == "ODOM") return parseOdom(c);
  if (type == "IMU") return parseImu(c);
  CarmenParam p;
  p.name = c.word();
  p.value = c.word();
  if (p.name.empty() || p.value.empty()) c.fail("expected 'PARAM name value'");
  return p;
}

}  // namespace slamnav::io
